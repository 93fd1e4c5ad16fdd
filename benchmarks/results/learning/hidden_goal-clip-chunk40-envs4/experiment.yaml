date: 2026-12-18
world: earlier
question: >-
  How do the paper's clipped baselines (Nav A3C*, FF A3C*) do on hidden_goal with chunks of 40 over 4
  envs, the trainer under which Nav A3C+D2 took off sooner (hidden_goal-chunk40-envs4)?
changes: >-
  Rewards clipped (agent.options.reward_clip=true), chunks of 40 over 2 envs per worker (4 envs)
  instead of 10 over 16, the sync collector (trainer.collector=sync trainer.chunk_len=40
  trainer.envs_per_worker=2); 1M agent steps (trainer.total_steps=1000000). The same as navrl-train
  experiment=hidden_goal agent=AGENT agent.options.reward_clip=true.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c,ff_a3c --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-clip-chunk40-envs4 trainer=batched trainer.collector=sync
  trainer.chunk_len=40 trainer.envs_per_worker=2 agent.options.reward_clip=true
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  The longer chunks cost both baselines: Nav A3C* mean AUC 20.0 (sd 3.7; 18.6, 17.3, 24.2) and FF A3C*
  13.2 (sd 2.3; 10.6, 14.5, 14.5), against 21.7 and 22.4 with chunks of 10 (hidden_goal-clip);
  take-offs later (0.36-0.55M and 0.59-0.64M), finals 29.0-42.6 and 20.5-32.8.
