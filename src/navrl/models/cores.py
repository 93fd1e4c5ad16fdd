"""Recurrent cores: LSTM A3C and the stacked Nav A3C core (paper, section 3 and Fig. 2b-c).

Both are built from TorchRL's :class:`~torchrl.modules.LSTMModule`, so the
recurrent state travels in the TensorDict (``recurrent_state_*`` at the root,
``("next", recurrent_state_*)`` after a step), is zeroed at ``is_init`` in step
mode, and a chunk with episode starts inside runs in one call under
``set_recurrent_mode(True)``. The feed-forward agent has no core: its heads
read f_t directly.
"""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModule, TensorDictSequential
from tensordict.utils import NestedKey
from torch import nn
from torchrl.modules import LSTMModule

from navrl import keys


class Concat(nn.Module):
    """Concatenates its inputs along the last dimension (a picklable stand-in for a lambda)."""

    def forward(self, *tensors: torch.Tensor) -> torch.Tensor:
        return torch.cat(tensors, dim=-1)


def _lstm(
    input_size: int, hidden_size: int, in_key: NestedKey, out_key: NestedKey, h: str, c: str
) -> LSTMModule:
    return LSTMModule(
        input_size=input_size,
        hidden_size=hidden_size,
        in_keys=[in_key, h, c, keys.IS_INIT],
        out_keys=[out_key, ("next", h), ("next", c)],
    )


def make_lstm_core(in_features: int = 256, hidden_size: int = 256) -> TensorDictSequential:
    """LSTM A3C core: f_t -> LSTM 256 -> h_t (Fig. 2b)."""
    return TensorDictSequential(
        _lstm(in_features, hidden_size, keys.FEATURES, keys.HIDDEN, keys.RECURRENT_STATE_H, keys.RECURRENT_STATE_C)
    )


def make_nav_core(
    in_features: int = 256,
    *,
    lstm1_size: int = 64,
    lstm2_size: int = 256,
    velocity_size: int = 6,
    n_actions: int = 8,
) -> TensorDictSequential:
    """Nav A3C stacked core (Fig. 2c, appendix B).

    keys.LSTM1 (64 or 128 units) reads [f_t, r_{t-1}]; LSTM2 (256 units) reads
    [f_t, LSTM1 output, v_t, a_{t-1} one-hot] and outputs h_t.

    Args:
        in_features: size of f_t.
        lstm1_size: units of the first LSTM (64 or 128 in the paper).
        lstm2_size: units of the second LSTM (256 in the paper).
        velocity_size: size of v_t (6: translational and rotational, agent frame).
        n_actions: size of the one-hot a_{t-1}.
    """
    lstm2_in = in_features + lstm1_size + velocity_size + n_actions
    return TensorDictSequential(
        TensorDictModule(Concat(), in_keys=[keys.FEATURES, keys.PREV_REWARD], out_keys=[keys.LSTM1_INPUT]),
        _lstm(
            in_features + 1, lstm1_size, keys.LSTM1_INPUT, keys.LSTM1, keys.RECURRENT_STATE_H1, keys.RECURRENT_STATE_C1
        ),
        TensorDictModule(
            Concat(),
            in_keys=[keys.FEATURES, keys.LSTM1, keys.VELOCITY, keys.PREV_ACTION],
            out_keys=[keys.LSTM2_INPUT],
        ),
        _lstm(lstm2_in, lstm2_size, keys.LSTM2_INPUT, keys.HIDDEN, keys.RECURRENT_STATE_H2, keys.RECURRENT_STATE_C2),
    )
