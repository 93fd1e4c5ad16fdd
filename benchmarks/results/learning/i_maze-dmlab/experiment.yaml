date: 2026-12-21
world: dmlab
question: >-
  Does Nav A3C+D2 learn the paper's I-maze (the goal in one of four alcoves, the same all episode)
  within 2M agent steps with trainer=batched's defaults, and does it return to the goal faster than it
  first finds it (the paper: 8.8 s to the first goal, 2.5 s to later ones)?
changes: >-
  none from the defaults (trainer=batched, the async collector, chunks of 10 over 16 envs, entropy
  1e-2, the rate annealed) but the budget, 2M agent steps (70 minutes here at 473 agent steps/s); the
  paper-tables protocol's first configuration for the maze (FF A3C* in i_maze-clip-dmlab), replaced by
  the I-maze screen's (i_maze-best) when the clipped FF A3C* did not leave uniform under it
command: >-
  python benchmarks/learning.py --maze i_maze --agents nav_a3c_d2 --seeds 0 --steps 2000000 --out
  benchmarks/results/learning/i_maze-dmlab trainer=batched
seeds: [0]
budget: 2000000 agent steps
verdict: >-
  It learns to reach the goal but not to remember it. Seed 0 leaves random at 0.5M agent steps and
  levels off at about 100 per episode from 0.7M to 2M (AUC 80.9, final 113.4, 41 % of scripted 277.3;
  paper 203.5 and 268). navrl-eval episodes=100 (nav_a3c_d2-seed0/eval.json): goals 100/100, score
  108.5, but latency 5.47 s to the first goal and 5.39 s to later ones (paper 8.8 s : 2.5 s): after each
  respawn it searches the arms again (eval/trajectories.png), as the paper's FF A3C* does; position
  accuracy 81.3 % (paper 62.3), entropy 2.07 -> 0.49 over the run.
