date: 2026-12-24
world: dmlab
question: >-
  On the I-maze, does Nav A3C+D2 learn to return to the goal from memory (the paper: 8.8 s to the first
  goal, 2.5 s to later ones) once the corridor's two ends can be told apart from its spawns?
changes: >-
  The I-maze with two more cue panels (i_maze_cues.txt, beside this file; maze.name names it): on the
  walls that close the corridor's view at each end (row 5, columns 2 and 12: '5' magenta west, '6'
  cyan east), in sight from every spawn; the geometry is unchanged. Trained as i_maze-best's Nav A3C+D2
  (the screen's sample 1: trainer=batched over 2 x 2 envs, lr 2.4e-4 held constant, entropy 2.7e-3,
  chunks of 50), 2M agent steps, seed 0.
command: >-
  D=benchmarks/results/learning/i_maze_cues-s1; python benchmarks/learning.py --maze i_maze --agents
  nav_a3c_d2 --seeds 0 --steps 2000000 --out $D maze.name=$D/i_maze_cues.txt +maze.options.random_goal=true
  trainer=batched trainer.anneal_lr=false trainer.envs_per_worker=2 trainer.lr=2.4e-4
  loss.entropy_coeff=2.7e-3 trainer.chunk_len=50 && navrl-eval run_dir=$D/nav_a3c_d2-seed0 episodes=100
  video=false
compare: >-
  navrl-report benchmarks/results/learning/i_maze_cues-s1 benchmarks/results/learning/i_maze-best/nav_a3c_d2-seed0
  --out /tmp/cues_report --finished-only; the latencies of the two eval.json files
seeds: [0]
budget: 2000000 agent steps
verdict: >-
  Running: cut at 708k agent steps by the session's end (19, 30, 27, 41, 38, 55, 59 per 100k, as
  i_maze-best's seed 0 on the map without the two panels: 21, 27, 32, 49, 65, 71, 61), its checkpoint
  carried in git: the command resumes it.
