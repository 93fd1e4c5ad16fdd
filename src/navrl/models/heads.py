"""Output heads: policy, value, depth (D1, D2), loop closure (L), reward prediction (R).

Policy and value are separate linear layers on the top representation
(section 3). The auxiliary heads are one-hidden-layer MLPs of 128 units
(appendix B); reward prediction follows UNREAL (Jaderberg et al., 2017), as in
section 5.3 of the paper.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn


def _mlp(in_features: int, out_features: int, hidden: int = 128) -> nn.Sequential:
    return nn.Sequential(nn.Linear(in_features, hidden), nn.ReLU(), nn.Linear(hidden, out_features))


class DepthHead(nn.Module):
    """Depth prediction g_d (D1, from f_t) or g'_d (D2, from h_t): MLP 128 -> 64 outputs x 8 bands.

    Section 3.1 and appendix B. With ``n_classes=None`` (the "[MSE]" variant) it
    regresses one value per depth pixel instead.

    Args:
        in_features: size of the input representation.
        depth_shape: shape of the depth target, ``(4, 16)`` in the paper.
        n_classes: number of depth bands (8), or ``None`` for regression.

    Returns (forward):
        logits ``(*batch, *depth_shape, n_classes)`` or depths ``(*batch, *depth_shape)``.
    """

    def __init__(
        self, in_features: int, depth_shape: Sequence[int] = (4, 16), n_classes: int | None = 8
    ) -> None:
        super().__init__()
        self.depth_shape = tuple(depth_shape)
        self.n_classes = n_classes
        self._out_shape = self.depth_shape + ((n_classes,) if n_classes is not None else ())
        self.mlp = _mlp(in_features, int(torch.Size(self._out_shape).numel()))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.mlp(x).reshape(*x.shape[:-1], *self._out_shape)


class LoopClosureHead(nn.Module):
    """Loop-closure detector g_l on h_t: MLP 128 -> 2-way softmax (section 3.2, appendix B)."""

    def __init__(self, in_features: int) -> None:
        super().__init__()
        self.mlp = _mlp(in_features, 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.mlp(x)


class RewardPredictionHead(nn.Module):
    """UNREAL reward prediction: conv features of 3 frames -> FC 128 -> 3 classes.

    Classes are zero, positive and negative reward (Jaderberg et al., 2017;
    section 5.3 of the paper).

    Args:
        conv_features: size of one frame's flattened conv features.
        n_frames: frames per item (3).
    """

    def __init__(self, conv_features: int, n_frames: int = 3) -> None:
        super().__init__()
        self.n_frames = n_frames
        self.mlp = _mlp(conv_features * n_frames, 3)

    def forward(self, frame_features: torch.Tensor) -> torch.Tensor:
        """``frame_features``: ``(*batch, n_frames, conv_features)`` -> logits ``(*batch, 3)``."""
        return self.mlp(frame_features.flatten(-2))
