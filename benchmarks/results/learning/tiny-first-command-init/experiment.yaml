date: 2026-12-25
world: dmlab
question: >-
  Why does the first command fail on seed 0 (sync collector, where the timing cannot matter): its initial
  parameters or its experience (envs, spawns, sampled actions)? And does an initialisation under which the
  untrained encoder sees fix it?
changes: >-
  trainer.collector=sync, seed 0 or 1; the agent's initial parameters drawn from another seed than the rest of
  the run (--child init_seed:N); PyTorch's default initialisation (agent.options.init=torch) except in
  orthogonal-sync-seed0; one run with loss.entropy_coeff=3e-2.
command: >-
  O=benchmarks/results/learning/tiny-first-command-init;
  navrl-train seed=0 trainer.collector=sync agent.options.init=torch hydra.run.dir=$O/torch-sync-seed0;
  python benchmarks/first_command.py --child init_seed:0 seed=1 trainer.collector=sync agent.options.init=torch hydra.run.dir=$O/torch-sync-seed1-init0;
  python benchmarks/first_command.py --child init_seed:1 seed=0 trainer.collector=sync agent.options.init=torch hydra.run.dir=$O/torch-sync-seed0-init1;
  navrl-train seed=0 trainer.collector=sync agent.options.init=torch loss.entropy_coeff=3e-2 hydra.run.dir=$O/torch-sync-seed0-entropy3e-2;
  navrl-train seed=0 trainer.collector=sync hydra.run.dir=$O/orthogonal-sync-seed0;
  python benchmarks/init_spread.py;
  navrl-eval run_dir=$O/torch-sync-seed0 episodes=20 video=false human=null references=false
compare: python benchmarks/first_command.py --table --out benchmarks/results/learning/tiny-first-command-init
seeds: [0, 1]
budget: 150000 agent steps (4-5 minutes a run on 2 cores)
verdict: >-
  The initial parameters: seed 0's weights fail with seed 1's experience (final 25.6) and seed 1's weights learn
  with seed 0's (79.7), as seed 0 fails whole (26.9) and seed 1 learns (85.3 in the first-command issue's run). The untrained encoder is nearly
  blind under PyTorch's defaults (init_spread.json), and the failed policy runs to an arm's end and presses the
  wall (torch-sync-seed0/eval). With the orthogonal initialisation seed 0 learns (final 82.7); a stronger entropy
  bonus does not (24.8).
