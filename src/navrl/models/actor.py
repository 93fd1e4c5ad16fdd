"""``Actor``: the agent's policy for collection, one tensor pass per step (SPEC section 3).

:attr:`Agent.policy <navrl.models.agents.Agent.policy>` is the TorchRL composition
(``ProbabilisticActor`` over ``TensorDictSequential`` over ``LSTMModule``\\ s): it
writes every activation into the step's TensorDict and reshapes the whole
TensorDict at each LSTM, which costs about 2.2 ms per call on these CPUs whatever
the batch (the network itself: about 0.1 ms per env at batch 16). Collectors only
need the action and the next recurrent state, since the loss recomputes everything
over the chunk. :class:`Actor` reads the inputs once, runs the same submodules
(the same parameters; each LSTM step as ``torch.lstm_cell``, ``is_init`` zeroing
the incoming state as ``LSTMModule`` does) and writes ``action`` and ``("next",
recurrent_state_*)`` only. Its recurrent states equal the policy's to float rounding and
its actions equal the policy's for the same random state
(``tests/models/test_actor.py``); evaluation keeps using ``Agent.policy``, whose
activations the analyses read.
"""

from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.nn import InteractionType, TensorDictModuleBase, interaction_type
from torch import nn

from navrl import keys


def _lstm_modules(core: nn.Module) -> list[nn.Module]:
    """The ``LSTMModule``\\ s of a core, in order."""
    return [m for m in core.module if hasattr(m, "lstm")]


class Actor(TensorDictModuleBase):
    """Samples actions for a batch of env steps with one tensor pass through the agent.

    Args:
        agent: a :class:`~navrl.models.agents.Agent`; the actor holds its submodules
            (no copies), so it shares their parameters.
    """

    def __init__(self, agent: nn.Module) -> None:
        super().__init__()
        config = agent.config
        self.kind = config.core
        self.rgbd = config.rgbd
        self.encoder = agent.encoder.module
        self.policy_head = agent.policy_head.module
        lstms = [] if agent.core is None else _lstm_modules(agent.core)
        self.lstms = nn.ModuleList([m.lstm for m in lstms])
        # (h, c) keys of each LSTM, as its LSTMModule reads them at the root.
        self._state_keys = [(m.in_keys[1], m.in_keys[2]) for m in lstms]
        in_keys = [keys.PIXELS] + ([keys.DEPTH_IMAGE] if self.rgbd else [])
        if self.kind == "nav":
            in_keys += [keys.PREV_REWARD, keys.VELOCITY, keys.PREV_ACTION]
        if lstms:
            in_keys += [k for pair in self._state_keys for k in pair] + [keys.IS_INIT]
        self.in_keys = in_keys
        self.out_keys = [keys.ACTION, keys.POLICY_VERSION] + [("next", k) for pair in self._state_keys for k in pair]
        # The learner's update count when these parameters were sent (a trainer sets it; weight
        # syncing carries buffers): each step records it, so the learner can measure its policy lag.
        self.register_buffer("version", torch.zeros((), dtype=torch.long))

    def _step(self, lstm: nn.LSTM, x: torch.Tensor, h: torch.Tensor, c: torch.Tensor,
              reset: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """One step of ``lstm``'s single layer; ``h, c`` are ``(B, 1, hidden)`` as the TensorDict holds them.

        ``torch.lstm_cell`` on the layer's weights: for one step it is two to three
        times faster than ``nn.LSTM``'s oneDNN path (0.23 vs 0.67 ms at batch 4), and
        equal to it to float rounding (about 1e-7).
        """
        zeros = torch.zeros_like(h)
        h, c = torch.where(reset, zeros, h)[:, 0], torch.where(reset, zeros, c)[:, 0]
        h, c = torch.lstm_cell(x, (h, c), lstm.weight_ih_l0, lstm.weight_hh_l0, lstm.bias_ih_l0, lstm.bias_hh_l0)
        return h, h.unsqueeze(1), c.unsqueeze(1)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        batch = tensordict.batch_size
        flat = batch.numel()
        get = tensordict.get

        def inp(key):
            value = get(key)
            return value.reshape(flat, *value.shape[len(batch):])

        pixels = inp(keys.PIXELS)
        features = self.encoder(pixels, inp(keys.DEPTH_IMAGE) if self.rgbd else None)
        top = features
        states: list[torch.Tensor] = []
        if self.lstms:
            reset = inp(keys.IS_INIT).reshape(flat, 1, 1)
            (h1k, c1k), lstm1 = self._state_keys[0], self.lstms[0]
            if self.kind == "nav":
                x1 = torch.cat([features, inp(keys.PREV_REWARD)], dim=-1)
                y1, h1, c1 = self._step(lstm1, x1, inp(h1k), inp(c1k), reset)
                x2 = torch.cat([features, y1, inp(keys.VELOCITY), inp(keys.PREV_ACTION)], dim=-1)
                (h2k, c2k), lstm2 = self._state_keys[1], self.lstms[1]
                top, h2, c2 = self._step(lstm2, x2, inp(h2k), inp(c2k), reset)
                states = [h1, c1, h2, c2]
            else:
                top, h1, c1 = self._step(lstm1, features, inp(h1k), inp(c1k), reset)
                states = [h1, c1]
        logits = self.policy_head(top)
        if interaction_type() in (InteractionType.DETERMINISTIC, InteractionType.MODE):
            action = logits.argmax(-1)
        else:
            # Categorical(logits=logits).sample(), the same draw from the same random
            # state, without building the distribution (about 35 us a call here).
            action = torch.multinomial(torch.softmax(logits, -1), 1, True).squeeze(-1)
        tensordict.set(keys.ACTION, action.reshape(batch))
        tensordict.set(keys.POLICY_VERSION, self.version.expand(batch).clone())
        for key, value in zip(self.out_keys[2:], states):
            tensordict.set(key, value.reshape(*batch, *value.shape[1:]))
        return tensordict
