"""Auxiliary losses: depth (D1/D2), loop closure (L) and UNREAL reward prediction (R).

Depth and loop closure are online losses on the current chunk (paper, sections
3.1 and 3.2): they read the predictions the agent wrote for each step. Reward
prediction (section 5.3, after Jaderberg et al., 2017) trains on frame triples
replayed from a buffer, half of them followed by a non-zero reward.

Each loss returns ``loss_<name>`` already multiplied by its coefficient (the
paper's beta, a buffer) plus detached diagnostics.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import torch
import torch.nn.functional as F
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.data import LazyTensorStorage, ReplayBuffer
from torchrl.data.replay_buffers import RandomSampler
from torchrl.objectives import LossModule

from navrl import keys
from navrl.models.encoder import ConvEncoder


class DepthLoss(LossModule):
    """Depth prediction loss L_d (section 3.1): 64 independent 8-way cross-entropies, or MSE.

    Per step the loss is the mean over the 4 x 16 depth pixels of the
    cross-entropy against the band labels (``kind="classification"``) or of the
    squared error against the depth in [0, 1] (``kind="regression"``, the [MSE]
    variant); it is then averaged over the chunk.

    Args:
        kind: ``"classification"`` or ``"regression"``.
        name: output name; the loss is ``loss_<name>`` (``depth_d1``, ``depth_d2``).
        coeff: beta_d1 or beta_d2.
        reduction: ``"mean"`` or ``"sum"`` over batch and time.
    """

    @dataclass
    class _AcceptedKeys:
        """Configurable TensorDict keys (``set_keys(name=key)``).

        Attributes:
            prediction: the head's output.
            target: the band labels (classification) or depths (regression);
                ``None`` picks the one ``kind`` needs.
        """

        prediction: NestedKey = keys.PRED_DEPTH_D1
        target: NestedKey | None = None

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys
    _schedulable_buffers = frozenset({"coeff"})

    def __init__(
        self,
        kind: Literal["classification", "regression"] = "classification",
        *,
        name: str = "depth",
        coeff: float = 1.0,
        reduction: Literal["mean", "sum"] = "mean",
    ) -> None:
        super().__init__()
        if kind not in ("classification", "regression"):
            raise ValueError(f"kind must be 'classification' or 'regression', got {kind!r}")
        self.kind = kind
        self.name = name
        self.reduction = reduction
        self.register_coeff_buffer("coeff", coeff)

    @property
    def _target_key(self) -> NestedKey:
        if self.tensor_keys.target is not None:
            return self.tensor_keys.target
        return keys.DEPTH_CLASS if self.kind == "classification" else keys.DEPTH

    @property
    def in_keys(self) -> list[NestedKey]:
        return [self.tensor_keys.prediction, self._target_key]

    @property
    def out_keys(self) -> list[str]:
        stat = "accuracy" if self.kind == "classification" else "mae"
        return [f"loss_{self.name}", f"{self.name}_{stat}"]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        prediction = tensordict.get(self.tensor_keys.prediction)
        target = tensordict.get(self._target_key)
        if self.kind == "classification":
            per_pixel = F.cross_entropy(
                prediction.reshape(-1, prediction.shape[-1]), target.reshape(-1), reduction="none"
            ).reshape(target.shape)
            with torch.no_grad():
                stat = (prediction.argmax(-1) == target).float().mean()
        else:
            per_pixel = (prediction - target).pow(2)
            with torch.no_grad():
                stat = (prediction - target).abs().mean()
        # Mean over the depth pixels: one loss value per step.
        per_step = per_pixel.flatten(tensordict.ndim).mean(-1)
        loss = self.coeff * self._reduce_loss(per_step, tensordict)
        error, stat_name = (
            ("cross_entropy", "accuracy") if self.kind == "classification" else ("mse", "mae")
        )
        return TensorDict(
            {
                f"loss_{self.name}": loss,
                f"{self.name}_{error}": per_step.detach().mean(),
                f"{self.name}_{stat_name}": stat,
            },
            batch_size=[],
        )


class LoopClosureLoss(LossModule):
    """Loop-closure loss L_l (section 3.2): Bernoulli log-loss of a 2-way softmax.

    Diagnostics are precision and recall of the argmax prediction on the chunk,
    plus the true/false positive and false negative counts, so that a caller can
    aggregate them over many chunks.

    Args:
        name: output name (``loop_closure``).
        coeff: beta_l.
        reduction: ``"mean"`` or ``"sum"`` over batch and time.
    """

    @dataclass
    class _AcceptedKeys:
        """Configurable TensorDict keys (``set_keys(name=key)``).

        Attributes:
            prediction: the head's 2 logits.
            target: the int64 (1,) loop-closure label.
        """

        prediction: NestedKey = keys.PRED_LOOP_CLOSURE
        target: NestedKey = keys.LOOP_CLOSURE

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys
    _schedulable_buffers = frozenset({"coeff"})

    def __init__(
        self,
        *,
        name: str = "loop_closure",
        coeff: float = 1.0,
        reduction: Literal["mean", "sum"] = "mean",
    ) -> None:
        super().__init__()
        self.name = name
        self.reduction = reduction
        self.register_coeff_buffer("coeff", coeff)

    @property
    def in_keys(self) -> list[NestedKey]:
        return [self.tensor_keys.prediction, self.tensor_keys.target]

    @property
    def out_keys(self) -> list[str]:
        return [f"loss_{self.name}", f"{self.name}_precision", f"{self.name}_recall"]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        logits = tensordict.get(self.tensor_keys.prediction)
        target = tensordict.get(self.tensor_keys.target).reshape(logits.shape[:-1])
        per_step = F.cross_entropy(
            logits.reshape(-1, 2), target.reshape(-1), reduction="none"
        ).reshape(target.shape)
        loss = self.coeff * self._reduce_loss(per_step, tensordict)
        with torch.no_grad():
            predicted = logits.argmax(-1) == 1
            actual = target == 1
            tp = (predicted & actual).sum()
            fp = (predicted & ~actual).sum()
            fn = (~predicted & actual).sum()
        n = self.name
        return TensorDict(
            {
                f"loss_{n}": loss,
                f"{n}_cross_entropy": per_step.detach().mean(),
                f"{n}_precision": tp / (tp + fp).clamp_min(1),
                f"{n}_recall": tp / (tp + fn).clamp_min(1),
                f"{n}_tp": tp,
                f"{n}_fp": fp,
                f"{n}_fn": fn,
            },
            batch_size=[],
        )


def reward_class(reward: torch.Tensor) -> torch.Tensor:
    """UNREAL's reward classes: 0 for zero, 1 for positive, 2 for negative reward."""
    return torch.where(reward > 0, 1, torch.where(reward < 0, 2, 0)).long()


class RewardPredictionLoss(LossModule):
    """UNREAL reward prediction L_r (Jaderberg et al., 2017; paper section 5.3).

    Every call first adds the chunk's frame triples (s_{t-2}, s_{t-1}, s_t), each
    labelled with the class of the reward that follows s_t, to two TorchRL
    replay buffers, one for rewarding and one for non-rewarding triples; it then
    samples ``batch_size`` triples, half from each (all from one when the other is
    empty), and classifies them from the encoder's conv features. Triples that
    straddle an episode end, or start in the previous chunk, are not stored.

    Args:
        encoder: the agent's :class:`~navrl.models.ConvEncoder` (its conv stack is shared).
        head: the agent's reward head, reading ``frame_features``.

    Keyword Args:
        name: output name (``reward_prediction``).
        coeff: beta_r.
        capacity: triples kept per buffer.
        batch_size: triples per loss evaluation.
        n_frames: frames per triple (3).
        seed: seed of the buffers' sampling generator.
    """

    @dataclass
    class _AcceptedKeys:
        """Configurable TensorDict keys (``set_keys(name=key)``).

        Attributes:
            pixels: the uint8 frames.
            reward, done: read under ``"next"``.
        """

        pixels: NestedKey = keys.PIXELS
        reward: NestedKey = keys.REWARD
        done: NestedKey = keys.DONE

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys
    _schedulable_buffers = frozenset({"coeff"})

    def __init__(
        self,
        encoder: ConvEncoder,
        head: TensorDictModule,
        *,
        name: str = "reward_prediction",
        coeff: float = 1.0,
        capacity: int = 500,
        batch_size: int = 32,
        n_frames: int = 3,
        seed: int = 0,
    ) -> None:
        super().__init__()
        self.encoder = encoder
        self.head = head
        self.name = name
        self.batch_size = batch_size
        self.n_frames = n_frames
        self.register_coeff_buffer("coeff", coeff)
        self._generator = torch.Generator().manual_seed(seed)
        self.rewarding = self._make_buffer(capacity)
        self.non_rewarding = self._make_buffer(capacity)

    def _make_buffer(self, capacity: int) -> ReplayBuffer:
        return ReplayBuffer(
            storage=LazyTensorStorage(capacity),
            sampler=RandomSampler(),
            generator=self._generator,
        )

    @property
    def in_keys(self) -> list[NestedKey]:
        k = self.tensor_keys
        return [k.pixels, ("next", k.reward), ("next", k.done)]

    @property
    def out_keys(self) -> list[str]:
        return [f"loss_{self.name}", f"{self.name}_accuracy"]

    def triples(self, tensordict: TensorDictBase) -> TensorDictBase:
        """The chunk's frame triples within one episode, flat, with their reward classes."""
        k, n = self.tensor_keys, self.n_frames
        data = tensordict if tensordict.ndim > 1 else tensordict.unsqueeze(0)
        data = data.reshape(-1, data.shape[-1])  # [B, T]
        pixels = data.get(k.pixels)
        done = data.get(("next", k.done)).squeeze(-1)
        reward = data.get(("next", k.reward)).squeeze(-1)
        steps = data.shape[-1]
        if steps < n:
            return TensorDict({}, batch_size=[0])
        frames = pixels.unfold(1, n, 1).movedim(-1, 2)  # [B, T-n+1, n, H, W, C]
        # A triple ending at s_t is valid when no episode ended at t-n+1 .. t-1.
        crossed = done.float().unfold(1, n, 1)[..., :-1].sum(-1) > 0
        valid = ~crossed
        items = TensorDict(
            {keys.FRAMES: frames, keys.REWARD_CLASS: reward_class(reward[:, n - 1 :])},
            batch_size=frames.shape[:2],
        )
        return items[valid]

    def extend(self, tensordict: TensorDictBase) -> None:
        """Adds a chunk's triples to the buffers."""
        items = self.triples(tensordict)
        if items.numel() == 0:
            return
        rewarding = items.get(keys.REWARD_CLASS) != 0
        if rewarding.any():
            self.rewarding.extend(items[rewarding])
        if (~rewarding).any():
            self.non_rewarding.extend(items[~rewarding])

    def sample(self, batch_size: int | None = None) -> TensorDictBase:
        """``batch_size`` triples, half rewarding and half not when both buffers hold some."""
        batch_size = self.batch_size if batch_size is None else batch_size
        n_rewarding = len(self.rewarding)
        n_other = len(self.non_rewarding)
        if n_rewarding == 0 and n_other == 0:
            raise RuntimeError("the reward-prediction buffers are empty")
        half = batch_size // 2 if n_rewarding and n_other else (batch_size if n_rewarding else 0)
        parts = []
        if half:
            parts.append(self.rewarding.sample(half))
        if batch_size - half:
            parts.append(self.non_rewarding.sample(batch_size - half))
        return torch.cat(parts, 0)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        self.extend(tensordict)
        batch = self.sample().to(next(self.encoder.parameters()).device)
        frames = batch.get(keys.FRAMES)
        batch.set(keys.FRAME_FEATURES, self.encoder.convolve(frames))
        logits = self.head(batch).get(keys.PRED_REWARD)
        target = batch.get(keys.REWARD_CLASS)
        loss = self.coeff * F.cross_entropy(logits, target)
        with torch.no_grad():
            accuracy = (logits.argmax(-1) == target).float().mean()
        return TensorDict(
            {
                f"loss_{self.name}": loss,
                f"{self.name}_accuracy": accuracy,
                f"{self.name}_rewarding_fraction": (target != 0).float().mean(),
            },
            batch_size=[],
        )
