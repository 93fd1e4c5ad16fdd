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
  No: the two panels did not bring a return from memory within 2M agent steps. AUC 64.7, final 86.9
  (i_maze-best's seed 0 on the map without them: 54.8, 91.9), and the curve did not fall (19 to 85 per
  100k agent steps, level at 77-85 from 1.1M). navrl-eval episodes=100 (nav_a3c_d2-seed0/eval.json):
  goals 100/100, score 84.1 (random 7.96, scripted 273.4 on this map), latency 7.09 s to the first
  goal and 6.82 s to later ones (paper 8.8 s : 2.5 s), position accuracy 81.0 %. On the first 40 test
  episodes the goal's arm is the first arm entered in 29 % of the episodes' first segments and 23 % of
  the 326 segments after a goal, each goal arm weighing the same (side: 53 % and 45 %; navrl-eval
  episodes=40 out=/tmp/arms2/cues save_steps=true references=false, arm_choice_* in its eval.json): a
  search in an order of its own, at chance for four arms, as i_maze-best's seed 0 (27 % : 23 %), and
  the t-SNE of its top LSTM's cells does not group by goal (eval/tsne.png). The map stays a test;
  i_maze is unchanged.
