# @package _global_
# No experiment: the maze, trainer and values of config.yaml and the command line.
# An experiment is a named set of them that reproduces a documented result
# (docs/training.md, "Configuration").
