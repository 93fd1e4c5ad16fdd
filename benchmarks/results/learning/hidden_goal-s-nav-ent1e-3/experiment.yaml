date: 2026-12-16
world: earlier
question: >-
  In a 200k screen, does Nav A3C learn hidden_goal with a tenth of the entropy bonus (1e-3, inside the
  paper's range) instead of the batched 1e-2?
changes: >-
  loss.entropy_coeff=1e-3 (the default: 1e-2), 200k agent steps (trainer.total_steps=200000), Nav A3C only;
  otherwise the batched defaults of 2026-12-16 (2 x 8 envs, chunks of 10, Adam 3e-4 annealed, the sync
  collector, which the command pins).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c --seeds 0 --steps 200000
  --out benchmarks/results/learning/hidden_goal-s-nav-ent1e-3 trainer=batched trainer.collector=sync
  loss.entropy_coeff=1e-3
seeds: [0]
budget: 200000 agent steps
verdict: >-
  No: Nav A3C collapsed below random (AUC 1.74, final 0.9, against random 2.87; 50k means 2.5, 2.0, 1.4,
  1.0), onto pressing into walls as on tiny before, so the stronger bonus stays.
