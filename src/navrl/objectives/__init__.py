"""The A3C objective and the auxiliary losses as TorchRL LossModules (SPEC section 4)."""

from __future__ import annotations

from navrl.objectives.a3c import A3CLoss
from navrl.objectives.auxiliary import (
    DepthLoss,
    LoopClosureLoss,
    RewardPredictionLoss,
    reward_class,
)
from navrl.objectives.composite import CompositeLoss, make_loss

__all__ = [
    "A3CLoss",
    "CompositeLoss",
    "DepthLoss",
    "LoopClosureLoss",
    "RewardPredictionLoss",
    "make_loss",
    "reward_class",
]
