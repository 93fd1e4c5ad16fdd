# navrl-eval: test episodes, metrics, figures and a video of a trained run
# (SPEC section 6; docs/evaluation.md). Values only: every field is documented
# once, in navrl.evaluate.config.EvalConfig, which checks them.
#
#   navrl-eval run_dir=runs/tiny/nav_a3c_d2/2026-01-01_00-00-00 episodes=100
defaults:
  - override hydra/job_logging: stdout
  - _self_

run_dir: ???             # a navrl-train run directory (train_config.json, checkpoints/last.pt)
episodes: 100            # test episodes (the paper: 100)
policy: sample           # sample from pi (the paper) or greedy (its argmax)
seed: 0                  # test seeds and action sampling derive from it
out: null                # null: eval.json in run_dir, figures and video in run_dir/eval/
checkpoint: null         # null: run_dir/checkpoints/last.pt
test_maze: null          # null: the maze the run trained on (not `maze`: a navrl-train group)
maze_options:            # make_env overrides on top of the training maze's; null keeps them
  episode_steps: null    # env steps (60 Hz)
  random_goal: null
decoder_train_fraction: 0.5
position_labels: grid    # grid (the paper's 50 / 135 / 77 locations) or squares
figures: true
video: true
references: true         # the uniform-random and scripted-controller references
reference_episodes: null # null: as many as episodes
references_cache: null   # null: <out>/references.json
human: runs/human        # navrl-play recordings (file or folder): score as % of human; null: none
tsne_points: 1500
save_steps: false        # true: every step's record in <out>/steps.npz (large)

hydra:
  help:                  # `navrl-eval --help`: this file's options, not navrl-train's groups
    app_name: navrl-eval
    template: |-
      navrl-eval: test episodes, metrics, figures and a video of a trained run (docs/evaluation.md)

        navrl-eval run_dir=RUN_DIR [episodes=100] [policy=sample|greedy] [out=DIR] [KEY=VALUE ...]

      Options and their defaults (conf/eval.yaml; meanings: navrl.evaluate.config.EvalConfig):

      $CONFIG
  run:
    dir: .               # outputs go where `out` says; Hydra itself writes nothing
  output_subdir: null
  job:
    chdir: false
