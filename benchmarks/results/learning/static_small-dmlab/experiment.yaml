date: 2026-12-21
world: dmlab
question: "Does Nav A3C+D2 take off sooner on Static 1 on DeepMind Lab's scale than on the earlier world (static_small-const_lr-entropy_3e-3: half of the scripted score first reached at 2.75M and 2.03M agent steps)?"
changes: experiment=static1's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3), 3M agent steps, on DeepMind Lab's scale
command: python benchmarks/learning.py --maze static_small --agents nav_a3c_d2 --seeds 0,1 --steps 3000000 --out benchmarks/results/learning/static_small-dmlab trainer=batched trainer.anneal_lr=false loss.entropy_coeff=3e-3
compare: python benchmarks/before_after.py benchmarks/results/learning/static_small-const_lr-entropy_3e-3 benchmarks/results/learning/static_small-dmlab --out benchmarks/results/learning/static_small-dmlab/before_after.md
seeds: [0, 1]
budget: 3000000 agent steps
verdict: "Seed 0 reaches half of the scripted score at 2.45M against 2.75M on the earlier world and ends far higher: final 121.9 per episode, 85 % of scripted 143.9 (paper: 119), against 31.4 (54 %); AUC 30.5 against 11.8 (before_after.md). Seed 1 was stopped at 1.54M agent steps (97.3 per episode in its last window, checkpoint in git): the same command with --seeds 1 resumes it."
