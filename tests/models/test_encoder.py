from __future__ import annotations

import pytest
import torch

from navrl import keys
from navrl.models.encoder import ConvEncoder, conv_output_size, make_encoder


def test_conv_output_size_matches_the_layers():
    assert conv_output_size(84, 84) == (9, 9)  # (84-8)/4+1 = 20, (20-4)/2+1 = 9
    assert conv_output_size(32, 32) == (2, 2)
    for h, w in [(84, 84), (32, 32), (40, 48)]:
        enc = ConvEncoder(h, w)
        out = enc.conv(torch.zeros(1, 3, h, w))
        assert out.shape == (1, enc.conv_features)


def test_encoder_normalises_uint8_and_keeps_leading_dims():
    torch.manual_seed(0)
    enc = ConvEncoder(32, 32)
    pixels = torch.randint(0, 256, (2, 5, 32, 32, 3), dtype=torch.uint8)
    f = enc(pixels)
    assert f.shape == (2, 5, 256)
    assert (f >= 0).all()  # ReLU
    x = pixels.reshape(10, 32, 32, 3).permute(0, 3, 1, 2).float() / 255
    expected = enc.fc(enc.conv(x)).reshape(2, 5, 256)
    torch.testing.assert_close(f, expected)


def test_rgbd_encoder_reads_depth_as_a_fourth_channel():
    torch.manual_seed(0)
    enc = ConvEncoder(32, 32, depth_channel=True)
    assert enc.conv[0].in_channels == 4
    pixels = torch.randint(0, 256, (3, 32, 32, 3), dtype=torch.uint8)
    near, far = torch.zeros(3, 32, 32, 1), torch.ones(3, 32, 32, 1)
    assert not torch.allclose(enc(pixels, near), enc(pixels, far))
    with pytest.raises(ValueError, match="depth"):
        enc(pixels)
    with pytest.raises(ValueError, match=r"the depth image must be \(H, W, 1\) at the image's size \(32, 32\)"):
        enc(pixels, torch.zeros(3, 4, 16))  # the 4 x 16 target is not the input
    module = make_encoder(32, 32, depth_channel=True)
    assert module.in_keys == [keys.PIXELS, keys.DEPTH_IMAGE]


def test_too_small_images_are_refused():
    with pytest.raises(ValueError, match="too small"):
        ConvEncoder(16, 16)
