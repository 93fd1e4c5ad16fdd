date: 2026-12-16
world: earlier
question: >-
  Does Nav A3C+D2 learn hidden_goal sooner when the auxiliary losses get an Adam step of their own, as the
  paper's subordinated updates did, instead of one joint step with the RL loss?
changes: >-
  trainer.aux_update=separate (the default: joint; one Adam step on the RL loss and one, with its own
  Adam, on the auxiliary losses, each clipped alone), 300k agent steps (trainer.total_steps=300000), Nav
  A3C+D2 only; otherwise the batched defaults of 2026-12-16 (2 x 8 envs, chunks of 10, Adam 3e-4 annealed,
  entropy 1e-2, the sync collector, beta_d2=1; the command pins the last two, today's defaults being async
  and 0.1).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 300000
  --out benchmarks/results/learning/hidden_goal-s-separate trainer=batched trainer.collector=sync
  loss.beta_d2=1 trainer.aux_update=separate
seeds: [0]
budget: 300000 agent steps
verdict: >-
  No: it stayed near random (AUC 3.58, final 4.2, 50k means 3.1-4.1; random 2.87), against AUC 6.60 and
  final 4.5 for the joint step (hidden_goal-300k), no take-off; the joint step stays the default.
