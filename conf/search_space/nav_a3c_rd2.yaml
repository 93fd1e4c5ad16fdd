# @package hydra.sweeper.params
# nav_a3c_rd2: the weights of this agent's auxiliary heads (paper appendix B);
# the shared space is in sweep/random64.yaml, this file is picked by the agent's name.
# loss.beta_r (reward prediction) has no range in the paper and stays fixed.
# The paper's set; trainer=batched's default, 0.1, lies outside it
# (docs/experiments.md#2026-12-16-hidden_goal--the-depth-losss-weight-three-seeds-each):
# add it here to sample it.
loss.beta_d2: choice(1, 3.33, 10)
