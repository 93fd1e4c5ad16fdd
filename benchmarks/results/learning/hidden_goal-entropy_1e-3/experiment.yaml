date: 2026-12-16
world: earlier
question: >-
  Does a tenth of the entropy bonus (1e-3, inside the paper's range) make Nav A3C+D2 learn hidden_goal
  sooner than the batched 1e-2 (hidden_goal-300k) within 300k agent steps?
changes: >-
  loss.entropy_coeff=1e-3 (the default: 1e-2), 300k agent steps (trainer.total_steps=300000), Nav A3C+D2
  only; otherwise the batched defaults of 2026-12-16 (2 x 8 envs, chunks of 10, Adam 3e-4 annealed, the
  sync collector, beta_d2=1; the command pins the last two, today's defaults being async and 0.1).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 300000
  --out benchmarks/results/learning/hidden_goal-entropy_1e-3 trainer=batched trainer.collector=sync
  loss.beta_d2=1 loss.entropy_coeff=1e-3
seeds: [0]
budget: 300000 agent steps
verdict: >-
  No: AUC 6.62 against 6.60 with 1e-2, final 4.1 against 4.5, no take-off; it rose faster at first (12.5
  at 50k, 50k means 5.1 then 10.0) and fell back (entropy 1.36 at 300k against 1.62).
