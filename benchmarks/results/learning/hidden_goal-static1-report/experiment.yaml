date: 2026-12-18
world: earlier
question: >-
  With the Static 1 settings (entropy 3e-3, a constant learning rate) for all three agents, the
  paper's pairs (Nav A3C+D2 unclipped, the baselines clipped), does hidden_goal meet target 1 better
  than with the defaults?
changes: >-
  Report only (no runs of its own): Nav A3C+D2 seeds 0-2 from hidden_goal-const_lr-entropy_3e-3 and
  Nav A3C*, FF A3C* from hidden_goal-clip-const_lr-entropy_3e-3, all with trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 and the default async collector, 1M agent steps.
command: >-
  L=benchmarks/results/learning; navrl-report $L/hidden_goal-const_lr-entropy_3e-3/nav_a3c_d2-seed{0,1,2}
  $L/hidden_goal-clip-const_lr-entropy_3e-3 --out $L/hidden_goal-static1-report --finished-only
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  No: mean AUC Nav A3C+D2 29.7 > FF A3C* 23.2 > Nav A3C* 10.3 (table2.md), the lead of 6.5 under
  either agent's sd (11.2, 8.9), and Nav A3C* seed 1 never takes off (final 4.2); fewer clauses than
  the defaults, which stay hidden_goal's answer.
