"""Batches of collector deliveries, one chunk from each worker, and how old their policy was.

TorchRL's ``MultiAsyncCollector`` yields the workers' chunks in the order they
arrive. An update that took the first ``num_workers`` of them learned, when one
worker was faster, two chunks of that worker and none of the other's, and the
other's chunk, when it came, was older: which envs an update learned from and
how old the policy that collected them was depended on the machine's timing.

:class:`WorkerTaggedCollector` writes the delivering worker's index into each
chunk (``keys.WORKER``), and :class:`WorkerBatches` forms a batch from one chunk of
every worker. A worker that delivers again before the batch is complete replaces
its older chunk, which no update learns from: its steps are not counted, nor are the
episodes that end in it on the curve. The batch keeps the freshest policy's data and
every worker's envs weigh the same.
:class:`DeliveryStats` counts what timing did: chunks replaced, and the policy
lag, the updates between the parameters that acted in a step
(``keys.POLICY_VERSION``, written by :class:`~navrl.models.actor.Actor`) and the
ones that learn from it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import asdict, dataclass
from typing import Any

import torch
from tensordict import TensorDictBase
from torchrl.collectors import MultiAsyncCollector

from navrl import keys


@dataclass
class DeliveryStats:
    """Counters over a run's learned chunks; whole numbers, so they ride in a checkpoint's counters.

    Attributes:
        chunks: deliveries learned from: one per worker and update with ``async``, one per
            update (every worker's chunk stacked) with ``sync``.
        chunks_replaced: chunks no update learned from: their worker delivered again first.
        lag_steps: agent steps whose policy version was read.
        lag_sum: the sum of their policy lags, in updates.
        lag_max: the largest policy lag of a step.
    """

    chunks: int = 0
    chunks_replaced: int = 0
    lag_steps: int = 0
    lag_sum: int = 0
    lag_max: int = 0

    def add_lag(self, data: TensorDictBase, updates: int) -> None:
        """Adds the lag of every step of ``data`` learned after ``updates`` updates."""
        version = data.get(keys.POLICY_VERSION, None)
        if version is None:
            return
        lag = updates - version.long()
        self.lag_steps += lag.numel()
        self.lag_sum += int(lag.sum())
        self.lag_max = max(self.lag_max, int(lag.max()))

    def summary(self) -> dict[str, float | int | None]:
        """``summary.json``'s entries: ``policy_lag_mean``, ``policy_lag_max``, ``chunks_learned``, ``chunks_replaced``."""
        mean = self.lag_sum / self.lag_steps if self.lag_steps else None
        return {"policy_lag_mean": None if mean is None else round(mean, 4),
                "policy_lag_max": self.lag_max if self.lag_steps else None,
                "chunks_learned": self.chunks, "chunks_replaced": self.chunks_replaced}

    def counters(self) -> dict[str, int]:
        """The counters under checkpoint names (``deliveries_<field>``)."""
        return {f"deliveries_{k}": v for k, v in asdict(self).items()}

    @classmethod
    def from_counters(cls, counters: dict[str, int]) -> DeliveryStats:
        """The inverse of :meth:`counters`; a checkpoint without them starts at zero."""
        return cls(**{k: int(counters.get(f"deliveries_{k}", 0)) for k in asdict(cls())})


class WorkerTaggedCollector(MultiAsyncCollector):
    """TorchRL's ``MultiAsyncCollector`` with each delivery tagged with its worker (``keys.WORKER``).

    The collector knows the worker of a delivery only inside ``_get_from_queue``
    (which returns a copy of the worker's buffer); the tag is written there.
    """

    def _get_from_queue(self, timeout: float | None = None) -> tuple[int, int, TensorDictBase]:
        idx, j, out = super()._get_from_queue(timeout=timeout)
        if out is not None:
            out.set(keys.WORKER, torch.full(out.batch_size, idx, dtype=torch.long))
        return idx, j, out


def worker_of(data: TensorDictBase) -> int:
    """The index of the worker that delivered ``data`` (its :class:`WorkerTaggedCollector` tag)."""
    tag = data.get(keys.WORKER, None)
    if tag is None:
        raise RuntimeError("a chunk carries no worker tag: the async collector must be a WorkerTaggedCollector "
                           "(navrl.train.batched.make_collector builds one), or use trainer.collector=sync")
    return int(tag.reshape(-1)[0])


class WorkerBatches:
    """Iterates over ``[rows, T]`` batches of one chunk from each of ``workers`` workers.

    Args:
        collector: a :class:`WorkerTaggedCollector` (several workers) or any collector
            whose every yield is a whole batch (``workers=1``: a sync collector).
        T: the chunk length; each delivery is reshaped to ``[-1, T]``.
        workers: how many workers deliver.
        stats: where replaced chunks are counted.
    """

    def __init__(self, collector: Any, T: int, workers: int, stats: DeliveryStats) -> None:
        self.collector, self.T, self.workers, self.stats = collector, T, workers, stats

    def __iter__(self) -> Iterator[TensorDictBase]:
        if self.workers == 1:
            for data in self.collector:
                self.stats.chunks += 1
                yield data.reshape(-1, self.T)
            return
        pending: dict[int, TensorDictBase] = {}
        for data in self.collector:
            worker = worker_of(data)
            if worker in pending:
                self.stats.chunks_replaced += 1
            pending[worker] = data.reshape(-1, self.T)
            if len(pending) == self.workers:
                self.stats.chunks += self.workers
                yield torch.cat([pending[w] for w in sorted(pending)], 0)
                pending = {}
