date: 2026-12-22
world: dmlab
question: >-
  How does the paper's clipped memoryless baseline, FF A3C*, learn the I-maze within 2M agent steps
  under the configuration of its Nav A3C+D2 run (i_maze-dmlab), and does it have to search for the
  goal again after each respawn (the paper: 9.3 s to the first goal, 9.0 s to later ones)?
changes: >-
  trainer=batched's defaults as in i_maze-dmlab (the async collector, chunks of 10 over 16 envs,
  entropy 1e-2, the rate annealed), 2M agent steps, rewards clipped (agent.options.reward_clip=true)
command: >-
  python benchmarks/learning.py --maze i_maze --agents ff_a3c --seeds 0 --steps 2000000 --out
  benchmarks/results/learning/i_maze-clip-dmlab trainer=batched agent.options.reward_clip=true
seeds: [0]
budget: 2000000 agent steps
verdict: >-
  No: its policy never leaves uniform (entropy 2.06 over the first 250k agent steps, 1.99 over the
  last; uniform is 2.08) while the value learns the apples (explained variance 0.26 -> 0.73); AUC 11.5,
  final 12.1 (random 8.85). navrl-eval episodes=100 (ff_a3c-clip-seed0/eval.json): goals 33/100,
  score 8, latency 21.4 s : 20.8 s (paper 94/100, 102, 9.3 s : 9.0 s). Unclipped, under the same
  entropy bonus of 1e-2, Nav A3C+D2's entropy fell to 0.49 (i_maze-dmlab). Nav A3C* was not run at
  this setting (the I-maze screen took its place).
