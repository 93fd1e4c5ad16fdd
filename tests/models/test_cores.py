from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from torchrl.modules import set_recurrent_mode

from navrl import keys
from navrl.models.cores import make_lstm_core, make_nav_core

STATES = {
    "lstm": [("recurrent_state_h", 256), ("recurrent_state_c", 256)],
    "nav": [
        ("recurrent_state_h1", 64),
        ("recurrent_state_c1", 64),
        ("recurrent_state_h2", 256),
        ("recurrent_state_c2", 256),
    ],
}


def _chunk(batch: int, steps: int, is_init: torch.Tensor) -> TensorDict:
    g = torch.Generator().manual_seed(0)
    return TensorDict(
        {
            keys.FEATURES: torch.rand(batch, steps, 256, generator=g),
            keys.PREV_REWARD: torch.randn(batch, steps, 1, generator=g),
            keys.VELOCITY: torch.randn(batch, steps, 6, generator=g),
            keys.PREV_ACTION: torch.nn.functional.one_hot(
                torch.randint(0, 8, (batch, steps), generator=g), 8
            ).float(),
            keys.IS_INIT: is_init.unsqueeze(-1),
        },
        batch_size=[batch, steps],
    )


def test_nav_core_input_sizes():
    core = make_nav_core(256, lstm1_size=128)
    lstm1, lstm2 = core.module[1].lstm, core.module[3].lstm
    assert (lstm1.input_size, lstm1.hidden_size) == (257, 128)  # [f_t, r_{t-1}]
    assert (lstm2.input_size, lstm2.hidden_size) == (
        256 + 128 + 6 + 8,
        256,
    )  # [f_t, h1, v_t, a_{t-1}]


@pytest.mark.parametrize("kind", ["lstm", "nav"])
def test_recurrent_mode_over_a_chunk_with_resets_equals_stepping(kind):
    torch.manual_seed(0)
    core = make_lstm_core() if kind == "lstm" else make_nav_core()
    batch, steps = 2, 9
    is_init = torch.zeros(batch, steps, dtype=torch.bool)
    is_init[0, 0] = True  # row 0 starts an episode, and another at t=4
    is_init[0, 4] = True
    is_init[1, 6] = True  # row 1 starts mid-episode, with a non-zero state
    chunk = _chunk(batch, steps, is_init)
    for name, size in STATES[kind]:
        state = torch.randn(batch, steps, 1, size)
        state[is_init] = 0  # episodes start from zeros (the primer's value at a reset)
        chunk.set(name, state)

    # Step by step, carrying ("next", state) into the next step's root.
    with torch.no_grad():
        carried = {name: chunk[:, 0].get(name) for name, _ in STATES[kind]}
        outputs = []
        for t in range(steps):
            td = chunk[:, t].clone()
            td.update(carried)
            core(td)
            outputs.append(td.get(keys.HIDDEN))
            carried = {name: td.get(("next", name)) for name, _ in STATES[kind]}
        stepped = torch.stack(outputs, 1)
        with set_recurrent_mode(True):
            recurrent = core(chunk.clone())
    torch.testing.assert_close(recurrent.get(keys.HIDDEN), stepped, atol=1e-5, rtol=1e-5)
    # The state at the end of the chunk is the stepped one (used to bootstrap).
    for name, _ in STATES[kind]:
        torch.testing.assert_close(
            recurrent.get(("next", name))[:, -1], carried[name], atol=1e-5, rtol=1e-5
        )
    if kind == "nav":
        assert recurrent.get(keys.LSTM1).shape == (batch, steps, 64)
