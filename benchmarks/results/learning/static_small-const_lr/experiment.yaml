date: 2026-12-17
world: earlier
question: Is the learning rate's annealing (a third of its start at 2M) what holds Nav A3C+D2's policy near uniform on Static 1?
changes: the rate held at 3e-4 instead of annealed to 0 over the 3M (trainer.anneal_lr=false); otherwise the batched defaults (entropy 1e-2, beta_d2 0.1)
command: python benchmarks/learning.py --maze static_small --agents nav_a3c_d2 --seeds 0 --steps 3000000 --out benchmarks/results/learning/static_small-const_lr trainer=batched trainer.anneal_lr=false
seeds: [0]
budget: 3000000 agent steps
verdict: >-
  No: the run matches the annealed one (static_small) within a seed's noise, AUC 5.93 against 5.98 and 7.9 over
  the last 250k against 8.2 (final window 7.7), its entropy ending at the same 1.80.
