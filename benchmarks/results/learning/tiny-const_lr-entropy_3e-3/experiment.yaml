date: 2026-12-17
world: earlier
question: Do the two settings that made Static 1 learn (a constant learning rate, entropy 3e-3) help or hurt on tiny, i.e. should they become the batched defaults?
changes: >-
  the rate held at 3e-4 instead of annealed and an entropy bonus of 3e-3 instead of 1e-2
  (trainer.anneal_lr=false loss.entropy_coeff=3e-3); otherwise the batched defaults
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-const_lr-entropy_3e-3 trainer=batched trainer.anneal_lr=false loss.entropy_coeff=3e-3
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  They hurt two agents, so the defaults stay and experiment=static1 names these settings: mean AUC
  Nav A3C+D2 17.2 (15.8, 18.6) against tiny-final's 27.7, FF A3C 34.3 (35.3, 33.4) against 41.9 and unstable
  (seed 1 ends collapsed at 7.5), Nav A3C 35.2 (31.6, 38.8) against 32.7 with the highest finals (76.2, 85.4).
