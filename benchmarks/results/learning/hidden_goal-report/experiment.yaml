date: 2026-12-17
world: earlier
question: >-
  Does Nav A3C+D2 with the batched defaults (unclipped) lead the paper's clipped baselines Nav A3C*
  and FF A3C* on hidden_goal by mean AUC, by more than its seeds' spread?
changes: >-
  Report only (no runs of its own): Nav A3C+D2 seeds 0-4 from hidden_goal-beta_d2_0.1
  (trainer.collector=sync loss.beta_d2=0.1) and Nav A3C*, FF A3C* seeds 0-2 from hidden_goal-clip
  (trainer.collector=sync agent.options.reward_clip=true); chunks of 10 over 16 envs, 1M agent steps.
command: >-
  C=benchmarks/results/learning/hidden_goal-clip; navrl-report
  benchmarks/results/learning/hidden_goal-beta_d2_0.1 $C/ff_a3c-clip-seed{0,1,2}
  $C/nav_a3c-clip-seed{0,1,2} --out benchmarks/results/learning/hidden_goal-report --finished-only
seeds: [0, 1, 2, 3, 4]
budget: 1000000 agent steps
verdict: >-
  First, but not by more than its spread: mean AUC Nav A3C+D2 25.2 over five seeds (sd 7.8;
  16.2-35.8) against FF A3C* 22.4 and Nav A3C* 21.7 (table2.md); its finals 44.1-57.7 are above every
  clipped run's (31.5-39.3); take-offs 0.34-0.60M, between FF A3C*'s 0.28-0.41M and Nav A3C*'s
  0.40-0.48M (runs.csv).
