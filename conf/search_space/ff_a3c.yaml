# @package hydra.sweeper.params
# ff_a3c: no auxiliary head with a sampled weight (sweep/random64.yaml holds the
# shared space). The file is picked by the agent's name (docs/sweeps.md).
