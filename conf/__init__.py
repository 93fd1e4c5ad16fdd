"""navrl-train's Hydra config tree (package data; see docs/training.md)."""
