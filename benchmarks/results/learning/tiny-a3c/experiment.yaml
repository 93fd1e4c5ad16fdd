date: 2026-12-16
world: earlier
question: Does the paper's trainer with the paper's values (trainer=a3c) learn tiny at the budget batched uses, 150k agent steps?
changes: >-
  trainer=a3c instead of the batched default: 2 Hogwild workers, chunks of 50, shared RMSProp lr 2e-4
  annealed, eps 0.1, entropy 5e-4, beta_d2 1 (overrides trainer=a3c trainer.total_steps=150000)
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2 --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-a3c trainer=a3c
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  Yes: Nav A3C+D2 reaches AUC 34.5 and 29.1, final 47.6 and 41.5 (random 7.2), about two thirds of
  batched's AUC (55.8, 42.4 in docs/performance.md) in about twice the wall time (290, 317 s against 154, 150 s);
  its RMSProp acts as SGD at lr / sqrt(eps) for 99 % of the parameters.
