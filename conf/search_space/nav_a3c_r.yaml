# @package hydra.sweeper.params
# nav_a3c_r: the paper gives no range for the reward-prediction weight, so
# loss.beta_r stays fixed (1.0; override it on the command line). The shared space
# is in sweep/random64.yaml; this file is picked by the agent's name (docs/sweeps.md).
