"""The convolutional encoder shared by every agent (paper, appendix B.2)."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torch import nn

from navrl import keys


def conv_output_size(height: int, width: int) -> tuple[int, int]:
    """Spatial size after conv 8x8/4 then conv 4x4/2 (no padding)."""
    h, w = (height - 8) // 4 + 1, (width - 8) // 4 + 1
    return (h - 4) // 2 + 1, (w - 4) // 2 + 1


class ConvEncoder(nn.Module):
    """Conv 8x8 stride 4, 16 maps -> conv 4x4 stride 2, 32 maps -> FC 256 (f_t), ReLU.

    The architecture of Mnih et al. (2016) used in Mirowski et al. (2017), appendix B.
    Takes uint8 channels-last images with any leading batch/time dimensions and
    scales them to [0, 1] inside. With ``depth_channel=True`` (the RGBD-input agent
    of appendix C.2) the env's depth image (``depth_image``: planar depth at the
    camera's resolution, in [0, 1]) is stacked as a fourth input channel.

    Args:
        height: image height in pixels.
        width: image width in pixels.
        depth_channel: add depth as a fourth input channel.
        features: size of f_t (256 in the paper).
    """

    def __init__(
        self, height: int, width: int, *, depth_channel: bool = False, features: int = 256
    ) -> None:
        super().__init__()
        out_h, out_w = conv_output_size(height, width)
        if out_h < 1 or out_w < 1:
            raise ValueError(
                f"images of {height}x{width} are too small for the encoder (need >= 20x20)"
            )
        self.height, self.width = height, width
        self.depth_channel = depth_channel
        self.conv = nn.Sequential(
            nn.Conv2d(4 if depth_channel else 3, 16, kernel_size=8, stride=4),
            nn.ReLU(),
            nn.Conv2d(16, 32, kernel_size=4, stride=2),
            nn.ReLU(),
            nn.Flatten(),
        )
        self.conv_features = 32 * out_h * out_w
        self.fc = nn.Sequential(nn.Linear(self.conv_features, features), nn.ReLU())
        self.features = features

    def convolve(self, pixels: torch.Tensor, depth: torch.Tensor | None = None) -> torch.Tensor:
        """Flattened conv-stack output, shape ``(*batch, conv_features)``.

        Args:
            pixels: uint8 ``(*batch, H, W, 3)``.
            depth: float ``(*batch, H, W, 1)`` in [0, 1]; required with ``depth_channel``.
        """
        batch = pixels.shape[:-3]
        x = pixels.reshape(-1, *pixels.shape[-3:]).permute(0, 3, 1, 2).float().div(255.0)
        if self.depth_channel:
            if depth is None:
                raise ValueError("this encoder takes depth as an input channel")
            if tuple(depth.shape[-3:]) != (*x.shape[-2:], 1):
                raise ValueError(f"the depth image must be (H, W, 1) at the image's size {tuple(x.shape[-2:])}, "
                                 f"got {tuple(depth.shape[-3:])}")
            d = depth.reshape(-1, *depth.shape[-3:]).permute(0, 3, 1, 2).to(x.dtype)
            x = torch.cat([x, d], dim=1)
        return self.conv(x).reshape(*batch, self.conv_features)

    def forward(self, pixels: torch.Tensor, depth: torch.Tensor | None = None) -> torch.Tensor:
        """Returns f_t, shape ``(*batch, features)``."""
        return self.fc(self.convolve(pixels, depth))


def make_encoder(
    height: int,
    width: int,
    *,
    depth_channel: bool = False,
    pixels_key: NestedKey = keys.PIXELS,
    depth_key: NestedKey = keys.DEPTH_IMAGE,
    out_key: NestedKey = keys.FEATURES,
) -> TensorDictModule:
    """Wraps a :class:`ConvEncoder` reading ``pixels`` (and depth for RGBD) into ``features``."""
    in_keys: Sequence[NestedKey] = [pixels_key, depth_key] if depth_channel else [pixels_key]
    return TensorDictModule(
        ConvEncoder(height, width, depth_channel=depth_channel),
        in_keys=list(in_keys),
        out_keys=[out_key],
    )
