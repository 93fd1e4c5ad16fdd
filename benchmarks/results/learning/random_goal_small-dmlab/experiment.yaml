date: 2026-12-24
world: dmlab
question: >-
  Random Goal 1 under Static 1's trainer configuration (static_small-dmlab, the same layout): is the
  mean AUC of Nav A3C+D2 above FF A3C*'s (paper 71.1, 37.5), and does its best run reach the goal in
  at least 90 of 100 test episodes with later goals found in under 0.8 of the first's latency (paper
  14.0 s : 7.1 s)?
changes: >-
  static_small-dmlab's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3)
  on random_goal_small (the goal drawn from 11 candidates and the fruit re-placed every episode), 3M
  agent steps; FF A3C* with rewards clipped (agent.options.reward_clip=true)
command: >-
  R=benchmarks/results/learning/random_goal_small-dmlab; T="trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3"; python benchmarks/learning.py --maze random_goal_small --agents nav_a3c_d2
  --seeds 0,1 --steps 3000000 --out $R $T && python benchmarks/learning.py --maze random_goal_small
  --agents ff_a3c --seeds 0,1 --steps 3000000 --out $R $T agent.options.reward_clip=true
seeds: [0, 1]
budget: 3000000 agent steps
verdict: >-
  Half: yes for the AUC, no for the test. Mean AUC Nav A3C+D2 27.9 (27.9, 27.8) > FF A3C* 11.0
  (10.2, 11.8), every Nav A3C+D2 seed above every FF A3C* seed (paper 71.1, 37.5). Nav A3C+D2's
  best run (seed 0) finds later goals in 0.70 of the first's latency (8.66 s : 6.07 s; paper 14.0 s
  : 7.1 s), under the 0.8 mark, but the goal in 69 of 100 test episodes, under the 90: each seed
  has learned a route through part of the maze's goal squares, not the whole (seed 0 the six in the
  west and south, every episode of theirs found, and 16 of the 47 of the other five; seed 1 the five
  in the south, 44 of their 44, and 13 of the 56 of the other six, most of those from a spawn
  beside the goal), and both curves still climb at 3M (the last half-million 8.7 per episode above
  the one before on seed 0: at that rate the paper's final, 96, is about 5 half-millions on, near
  5.5M agent steps). Random 6.82, scripted 164.7 over training; 4.31 and 157.4 on the test seeds.
  Nav A3C+D2 seed 0: AUC 27.9, final 54.2; 10.5, 11.8, 19.4, 29.6, 42.5 and 51.2 per episode over
  the six half-millions, five times random first at 1.21M agent steps and half of scripted at
  2.18M, the entropy from 1.5 to 0.7 and the explained variance from 0.1 to 0.6; tested
  (nav_a3c_d2-seed0/eval.json): goals 69/100, score 57.2, latency 8.66 s : 6.07 s, position
  accuracy 82.1 % (paper 85.5). Nav A3C+D2 seed 1: AUC 27.8, final 49.2; 11.8, 18.0, 35.3, 36.3,
  19.2 and 46.2 per episode over the half-millions, five times random first at 0.89M and half of
  scripted at 2.85M; it held about 42 per episode from 1.6M to 1.97M, fell to 5-13 over
  2.15-2.35M (its entropy from 0.85 to 1.0-1.3, after gradient norms of 108-227 against the clip
  of 40 at 1.76-1.95M) and climbed back to 46 over the last half-million; it was cut by a
  session's end at 1,780,640 agent steps and resumed from its checkpoint, 200k agent steps before
  the fall; tested (nav_a3c_d2-seed1/eval.json): goals 57/100, score 47.1, latency 5.83 s : 5.97 s,
  position accuracy 83.7 %. FF A3C* never takes off (five times random, 34.1): seed 0 AUC 10.2,
  final 10.9, 5.7, 7.7, 10.8, 11.5, 12.0 and 12.6 per episode over the half-millions, the entropy
  only from 2.0 to 1.7 and the explained variance at most 0.3, tested (ff_a3c-clip-seed0/eval.json)
  goals 39/100, score 9.6, latency 18.6 s : 16.4 s, position accuracy 45.7 %; seed 1 AUC 11.8, 5.4,
  7.9, 11.7, 14.1, 14.2 and 16.8 per episode over the half-millions (final 32.9 in its last 12.5k
  window, 17.0 over its last 200k), the entropy from 2.0 to 1.6, tested (ff_a3c-clip-seed1/eval.json,
  its best AUC, so Table 1's): goals 68/100, 1.6 goals per episode, score 22.8, latency 16.0 s :
  12.0 s (paper 11.0 s : 9.9 s), position accuracy 58.6 % from its conv features (paper 51.8). Both
  FF A3C* evals ran beside a training run.
