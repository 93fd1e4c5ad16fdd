date: 2026-12-16
world: earlier
question: >-
  Does the top of the paper's depth weights (beta_d2=10) make Nav A3C+D2 learn hidden_goal sooner than the
  default 1 (hidden_goal-300k) within 300k agent steps?
changes: >-
  A ten times stronger depth loss, loss.beta_d2=10 (the default of the day: 1), 300k agent steps
  (trainer.total_steps=300000), Nav A3C+D2 only; otherwise the batched defaults of 2026-12-16 (2 x 8
  envs, chunks of 10, Adam 3e-4 annealed, entropy 1e-2, the sync collector, which the command pins).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 300000
  --out benchmarks/results/learning/hidden_goal-beta_d2_10 trainer=batched trainer.collector=sync loss.beta_d2=10
seeds: [0]
budget: 300000 agent steps
verdict: >-
  No: AUC 3.07 and final 2.5 (random 2.87), against 6.60 and 4.5 with beta_d2=1, no take-off; the policy
  stayed near uniform (entropy 1.91 at 300k against 1.62) and predicted depth no better (D2 accuracy 0.70
  against 0.73).
