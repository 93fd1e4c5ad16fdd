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
  Running: Nav A3C+D2 seed 0 first, then Nav A3C* and FF A3C* seed 0, then the seeds 1.
