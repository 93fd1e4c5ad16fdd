date: 2026-12-21
world: dmlab
question: "Does Nav A3C+D2 take off sooner on Static 1 on DeepMind Lab's scale than on the earlier world (static_small-const_lr-entropy_3e-3: half of the scripted score first reached at 2.75M and 2.03M agent steps)?"
changes: experiment=static1's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3), 3M agent steps, on DeepMind Lab's scale
command: python benchmarks/learning.py --maze static_small --agents nav_a3c_d2 --seeds 0,1,2 --steps 3000000 --out benchmarks/results/learning/static_small-dmlab trainer=batched trainer.anneal_lr=false loss.entropy_coeff=3e-3
compare: python benchmarks/before_after.py benchmarks/results/learning/static_small-const_lr-entropy_3e-3 benchmarks/results/learning/static_small-dmlab --out benchmarks/results/learning/static_small-dmlab/before_after.md
seeds: [0, 1, 2]
budget: 3000000 agent steps
verdict: >-
  Half of the scripted score comes sooner on both seeds (2.45M and 1.41M against 2.75M and 2.03M on
  the earlier world; before_after.md). Seed 0 ends at 121.9 per episode, 85 % of scripted 143.9
  (paper: 119), AUC 30.5 against 11.8. Seed 1 peaks at 138.6 (1.91M agent steps), then collapses to
  the random policy's level within five updates at 1.93M and stays there to 3M (final 6.2, AUC 29.8
  against 18.5): a constant rate of 3e-4 with the weaker entropy bonus was not stable on seed 1.
  Seed 2 (a third seed, for Static 1's comparison with FF A3C* in static_small-clip-dmlab) takes off
  last: 4.7, 6.4, 8.2, 9.5, 14.8 and 94.2 per episode over the six half-millions, five times random
  first at 2.25M, half of scripted at 2.63M, final 116.7, AUC 23.3. Mean AUC over the three seeds
  27.9. Seed 2 was cut twice by the end of a session and resumed from its checkpoint.
