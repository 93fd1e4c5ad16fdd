date: 2026-12-24
world: dmlab
question: >-
  The I-maze under the paper-tables protocol: each agent at its best sample of the I-maze screen
  (by AUC over 1M agent steps), 2M agent steps on seeds 0 and 1, and 2 for the baselines. Is the mean
  AUC in the paper's order (Nav A3C+D2 > Nav A3C* > FF A3C*; paper 203.5, 143.3, 75.5)?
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
  benchmarks/learning.py --maze i_maze --agents nav_a3c --seeds 0,1,2 --steps 2000000 --out $B $T
  trainer.lr=2.4e-4 loss.entropy_coeff=2.7e-3 trainer.chunk_len=50 agent.options.reward_clip=true && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c --seeds 0,1,2 --steps 2000000 --out $B $T
  trainer.lr=2e-4 loss.entropy_coeff=2e-3 trainer.chunk_len=75 agent.options.reward_clip=true
seeds: [0, 1, 2]
budget: 2000000 agent steps
verdict: >-
  The mean AUC is in the paper's order, the two baselines by less than the spread between their
  seeds: Nav A3C+D2 54.8 and 62.2 (mean 58.5; finals 91.9 and 102.3; random 8.85, scripted 277.3) >
  Nav A3C* 35.6, 34.9 and 40.7 (mean 37.1) > FF A3C* 38.6, 33.5 and 37.0 (mean 36.4) (paper 203.5,
  143.3, 75.5). Nav A3C* seed 2 was cut at 1.525M agent steps by a session's end and resumed from its
  checkpoint. navrl-eval episodes=100 (the random and scripted references, 7.96 and 273.4, measured
  on the test seeds): Nav A3C+D2 seed 1, the higher AUC, goals 100/100, score 92.0, latency 6.69 s to
  the first goal and 6.24 s to later ones (paper 8.8 s : 2.5 s), the goal's arm entered first in 22 %
  of the first segments and 22 % of the segments after a goal (chance 25 %), position accuracy 74.1 %
  (paper 62.3); seed 0 goals 100/100, latency 7.75 s : 8.01 s. Nav A3C* seed 2, its best AUC: goals
  90/100, score 30.7, latency 11.8 s : 13.4 s, the goal's arm first in 31 % : 23 %, position accuracy
  56.8 %; seed 1: goals 86/100, score 50.5, latency 16.4 s : 6.29 s, 23 % : 26 %, 65.7 %. FF A3C*'s
  best run (seed 0) has no checkpoint, so its best run with one was tested, seed 2: goals 79/100,
  score 49.9, latency 15.4 s : 6.56 s (paper 9.3 s : 9.0 s), 23 % : 27 %, 51.8 % (paper 42.2). All
  three search the arms after each respawn (eval/trajectories.png) rather than return from memory
  (docs/experiments.md, "2026-12-24: the I-maze — a third seed for each baseline").
