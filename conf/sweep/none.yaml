# @package _global_
# No sweep. The paper's 64-sample random search (SPEC section 5) lands with the
# Optuna sweeper; a sweep config goes in this group and sets hydra.sweeper.
