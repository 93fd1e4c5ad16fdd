date: 2026-12-22
world: dmlab
question: >-
  How do the paper's clipped baselines, FF A3C* (no memory) and Nav A3C* (stacked LSTM, no auxiliary
  task), learn the I-maze within 2M agent steps under the configuration of its Nav A3C+D2 runs
  (i_maze-dmlab), and does FF A3C* have to search for the goal again after each respawn (the paper:
  9.3 s to the first goal, 9.0 s to later ones)?
changes: >-
  trainer=batched's defaults as in i_maze-dmlab (the async collector, chunks of 10 over 16 envs,
  entropy 1e-2, the rate annealed), 2M agent steps, rewards clipped (agent.options.reward_clip=true)
command: >-
  python benchmarks/learning.py --maze i_maze --agents ff_a3c --seeds 0 --steps 2000000 --out
  benchmarks/results/learning/i_maze-clip-dmlab trainer=batched agent.options.reward_clip=true &&
  python benchmarks/learning.py --maze i_maze --agents nav_a3c --seeds 0 --steps 2000000 --out
  benchmarks/results/learning/i_maze-clip-dmlab trainer=batched agent.options.reward_clip=true
seeds: [0]
budget: 2000000 agent steps
verdict: >-
  Running: FF A3C* seed 0 was cut by the session's end at 321k agent steps (10.4 per episode in its
  last window; random 8.85), its checkpoint in git; the first command resumes it, then Nav A3C* seed 0.
