date: 2026-12-17
world: earlier
question: Does a weaker entropy bonus (3e-3) with a constant learning rate let Nav A3C+D2 learn Static 1 within 3M agent steps, and Nav A3C beside it?
changes: >-
  entropy 3e-3 instead of 1e-2 and the rate held at 3e-4 instead of annealed (trainer.anneal_lr=false
  loss.entropy_coeff=3e-3, since named experiment=static1); Nav A3C+D2 seeds 0 and 1, Nav A3C seed 0;
  three runs cut by working sessions and resumed from their checkpoints
command: >-
  python benchmarks/learning.py --maze static_small --agents nav_a3c_d2 --seeds 0,1 --steps 3000000 --out
  benchmarks/results/learning/static_small-const_lr-entropy_3e-3 trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 && python benchmarks/learning.py --maze static_small --agents nav_a3c --seeds 0
  --steps 3000000 --out benchmarks/results/learning/static_small-const_lr-entropy_3e-3 trainer=batched
  trainer.anneal_lr=false loss.entropy_coeff=3e-3
seeds: [0, 1]
budget: 3000000 agent steps
verdict: >-
  Yes for Nav A3C+D2: both seeds pass the 29.1 mark (over 50k windows at 2.65-2.7M and 1.9-1.95M), scoring
  35.1 and 39.5 over the last 250k (60 % and 68 % of scripted 58.2), AUC 11.76 and 18.46, final 31.4 and 39.6.
  Nav A3C stays near random for 2.5M: AUC 3.28, 6.4 over its last 250k (final window 2.1).
