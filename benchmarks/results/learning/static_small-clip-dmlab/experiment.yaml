date: 2026-12-24
world: dmlab
question: >-
  Static 1's baselines under Nav A3C+D2's trainer configuration (static_small-dmlab): is the mean AUC
  of Nav A3C+D2 above FF A3C*'s and Nav A3C*'s (paper 104.3, 41.3, 60.1), and what is the ratio of Nav
  A3C+D2's to Nav A3C*'s (paper 1.74)?
changes: >-
  static_small-dmlab's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3),
  rewards clipped (agent.options.reward_clip=true), 3M agent steps, FF A3C* and Nav A3C* on seeds 0
  and 1
command: >-
  S=benchmarks/results/learning/static_small-clip-dmlab; T="trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 agent.options.reward_clip=true"; python benchmarks/learning.py --maze
  static_small --agents ff_a3c --seeds 0,1 --steps 3000000 --out $S $T && python benchmarks/learning.py
  --maze static_small --agents nav_a3c --seeds 0,1 --steps 3000000 --out $S $T
seeds: [0, 1]
budget: 3000000 agent steps
verdict: >-
  No, not over both: mean AUC FF A3C* 42.8 (paper 41.3) > Nav A3C+D2 27.9 over its three seeds
  (104.3) > Nav A3C* 9.4 (60.1), so Nav A3C+D2's ratio to Nav A3C* is 3.0 (paper 1.74) but FF A3C*
  leads. FF A3C*'s two seeds (23.4, 62.3) lay on either side of Nav A3C+D2's first two (30.5, 29.8);
  Nav A3C+D2's third (23.3, static_small-dmlab) settles the order without a third of FF A3C*'s: to
  bring FF A3C*'s mean over three seeds under 27.9, that seed's AUC would have to be below 3 x 27.89
  - 85.68 = -2.0, under any policy's (random 3.69), so FF A3C* keeps two seeds. Nav A3C*
  seed 0: AUC 7.2, final 16.6, never five times random; 3.9, 6.4, 6.4, 7.6, 7.9 and 10.7 per
  episode over the six half-millions, the entropy from 1.8 to 1.5 and the explained variance at
  most 0.3 in any half-million (FF A3C*'s seeds 0.7 and 0.8 by their third); tested (nav_a3c-clip-seed0/eval.json):
  goals 33/100, 0.42 goals and 5.0 of the 7 fruit per episode, score 10.4, latency 24.5 s : 13.3 s,
  position accuracy 70.5 %: it covers the maze and eats the fruit but does not home on the goal,
  which clipping makes worth one apple. Nav A3C* seed 1: AUC 11.7, final 21.8; 6.0, 6.4, 10.1,
  11.6, 15.0 and 20.3, five times random first at 1.58M, the explained variance rising to 0.7 by
  3M: still climbing; tested (nav_a3c-clip-seed1/eval.json): goals 89/100, 3.13 goals and 5.1 fruit
  per episode, score 37.8, latency 17.8 s : 10.3 s, position accuracy 65.8 %. FF A3C* seed 1: AUC 62.3, final 106.0; 4.2, 11.7, 48.6, 89.3, 99.3 and 107.5,
  five times random at 0.84M and half scripted at 1.35M, no collapse (Nav A3C+D2 seed 1 fell to
  random at 1.93M); tested (ff_a3c-clip-seed1/eval.json): goals 100/100, score 114.0, latency
  6.56 s : 5.22 s, position accuracy 85.6 %. FF A3C* seed 0: AUC 23.4, final 76.9 (paper 79;
  random 3.69, scripted 143.9); 3.2, 6.0, 10.7, 15.8, 37.8 and 66.0, five times random at 1.59M
  and half scripted at 2.50M (Nav A3C+D2 seed 0: 0.84M and 2.43M), the entropy from 2.0 to 0.9
  and the explained variance from 0.2 to 0.8; tested (ff_a3c-clip-seed0/eval.json; the references
  of static_small-dmlab's test, random 3.63, scripted 144.9): goals 100/100, score 77.8 (paper
  84), latency 9.68 s : 7.49 s (paper 8.8 s : 8.7 s; Nav A3C+D2 seed 0 5.0 s : 4.8 s), position
  accuracy 87.4 % (paper 64.3). FF A3C* seed 1 was stopped at its start to test seed 0 and
  resumed from its checkpoint.
