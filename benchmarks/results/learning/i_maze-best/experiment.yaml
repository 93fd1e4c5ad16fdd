date: 2026-12-24
world: dmlab
question: >-
  The I-maze under the paper-tables protocol: each agent at its best sample of the I-maze screen
  (by AUC over 1M agent steps), 2M agent steps on seeds 0 and 1. Is the mean AUC in the paper's order
  (Nav A3C+D2 > Nav A3C* > FF A3C*; paper 203.5, 143.3, 75.5)?
changes: >-
  trainer=batched over 2 x 2 envs with the rate held constant; Nav A3C+D2 and Nav A3C* at sample 1
  (lr 2.4e-4, entropy 2.7e-3, chunks of 50), FF A3C* at sample 2 (lr 2e-4, entropy 2e-3, chunks of 75);
  rewards clipped for the * agents. Seed 0 of each agent is its 1M screen run continued to 2M (its
  directory copied with its checkpoint): the rate is constant, so its first 1M is what a fresh 2M run
  trains; the commands below train it afresh on a clone.
command: >-
  B=benchmarks/results/learning/i_maze-best; T="trainer=batched trainer.anneal_lr=false
  trainer.envs_per_worker=2"; python benchmarks/learning.py --maze i_maze --agents nav_a3c_d2 --seeds 0,1
  --steps 2000000 --out $B $T trainer.lr=2.4e-4 loss.entropy_coeff=2.7e-3 trainer.chunk_len=50 && python
  benchmarks/learning.py --maze i_maze --agents nav_a3c --seeds 0,1 --steps 2000000 --out $B $T
  trainer.lr=2.4e-4 loss.entropy_coeff=2.7e-3 trainer.chunk_len=50 agent.options.reward_clip=true && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c --seeds 0,1 --steps 2000000 --out $B $T
  trainer.lr=2e-4 loss.entropy_coeff=2e-3 trainer.chunk_len=75 agent.options.reward_clip=true
seeds: [0, 1]
budget: 2000000 agent steps
verdict: >-
  Running; Nav A3C+D2 and FF A3C* done on both seeds, Nav A3C* on seed 0. Nav A3C+D2: AUC 54.8 and
  62.2 (mean 58.5; finals 91.9 and 102.3; random 8.85, scripted 277.3). FF A3C*: 38.6 and 33.5 (mean
  36.0; finals 82.6 and 81.5), above Nav A3C*'s one seed (35.6) by 0.4, less than the seeds' spread.
  Seed 0: FF A3C* 38.6 > Nav A3C* 35.6 (finals 82.6, 36.1), so the two baselines swap places against
  the paper's order on this seed. Nav A3C+D2 seed 0 falls from 71 to 37 per 100k agent steps at 0.7M
  and climbs back to 60-75 over 1.1-2M; seed 1 climbs with dips (41 at 0.7M, 51 at 1.1M) to 83-91 over
  1.3-2M. FF A3C* seed 0 climbs all run (79 over its last 100k); Nav A3C* seed 0 holds 40-58 from
  1.1M. navrl-eval episodes=100 of Nav A3C+D2 (nav_a3c_d2-seed*/eval.json; the random and scripted
  references there, 7.96 and 273.4, are measured on the test seeds): seed 1, the higher AUC, goals
  100/100, score 92.0, latency 6.69 s to the first goal and 6.24 s to later ones (paper 8.8 s : 2.5
  s), position accuracy 74.1 % (paper 62.3), the goal's arm entered first in 22 % of the first
  segments and 22 % of the segments after a goal (chance 25 %); seed 0 goals 100/100, score 71.5,
  latency 7.75 s : 8.01 s, position accuracy 86.4 %. Both search the arms after each respawn
  (eval/trajectories.png) rather than return from memory. FF A3C* seed 1 climbs all run as seed 0 did
  (58 over its last 100k). Nav A3C* seed 1 was cut at 561k agent steps by the session's end (8-30 per
  100k so far), its checkpoint carried in git: the command resumes it; it decides the order of the two
  baselines.
