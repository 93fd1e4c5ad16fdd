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
  On seed 0 of each, yes for the AUC (Nav A3C+D2 27.9 against FF A3C*'s 10.2; paper 71.1, 37.5);
  FF A3C* seed 1 runs next. Nav A3C+D2 seed 1: AUC 27.8, final 49.2; 11.8, 18.0, 35.3, 36.3, 19.2
  and 46.2 per episode over the six half-millions, five times random first at 0.89M agent steps and
  half of scripted at 2.85M; it held about 42 per episode from 1.6M to 1.97M, then fell to 5-13 over
  2.15-2.35M (its entropy from 0.85 to 1.0-1.3, after gradient norms of 108-227 against the clip of
  40 at 1.76-1.95M) and climbed back to 46 over the last half-million; it was cut by a session's end
  at 1,780,640 agent steps and resumed from its checkpoint, 200k agent steps before the fall. Its
  AUC is below seed 0's, so seed 0 stays the tested run. Nav A3C+D2 seed 0: final 54.2 (random 6.82, scripted 164.7); 10.5, 11.8,
  19.4, 29.6, 42.5 and 51.2 per episode over the six half-millions, five times random first at 1.21M
  agent steps and half of scripted at 2.18M, the entropy from 1.5 to 0.7 and the explained variance
  from 0.1 to 0.6: still climbing at 3M; tested (nav_a3c_d2-seed0/eval.json; random 4.31, scripted
  157.4 on the test seeds): goals 69/100, score 57.2, latency 8.66 s : 6.07 s (ratio 0.70; paper
  14.0 s : 7.1 s), position accuracy 82.1 % (paper 85.5): every episode of the six goal squares in
  the west and south found, 16 of the 47 of the five in the north and east. FF A3C* seed 0 does not
  take off: AUC 10.2, final 10.9, 5.7, 7.7, 10.8, 11.5, 12.0 and 12.6 per episode over the
  half-millions, never five times random (34.1), the entropy only from 2.0 to 1.7 and the explained
  variance at most 0.3; tested (ff_a3c-clip-seed0/eval.json): goals 39/100, 0.56 goals and 3.1 fruit
  per episode, score 9.6, latency 18.6 s : 16.4 s (paper 11.0 s : 9.9 s), position accuracy 45.7 %
  from its conv features (paper 51.8). FF A3C* seed 0's eval ran beside Nav A3C+D2 seed 1's training.
