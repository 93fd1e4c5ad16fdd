"""One chunk from each worker a batch, and the policy lag of the steps learned."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict

from navrl import keys
from navrl.train.deliveries import DeliveryStats, WorkerBatches, worker_of


def deliveries(order: list[int], rows: int = 2, T: int = 3) -> list[TensorDict]:
    """Chunks tagged as WorkerTaggedCollector tags them: worker w's n-th chunk holds 100 w + n."""
    count = {w: 0 for w in order}
    out = []
    for w in order:
        count[w] += 1
        out.append(TensorDict({"x": torch.full((rows * T,), 100 * w + count[w]),
                               keys.WORKER: torch.full((rows * T,), w)}, [rows * T]))
    return out


def test_a_batch_takes_one_chunk_from_each_worker_in_worker_order() -> None:
    stats = DeliveryStats()
    batches = list(WorkerBatches(deliveries([1, 0, 0, 1]), 3, 2, stats))
    assert [b["x"][:, 0].tolist() for b in batches] == [[1, 1, 101, 101], [2, 2, 102, 102]]
    assert [tuple(b.shape) for b in batches] == [(4, 3)] * 2
    assert (stats.chunks, stats.chunks_replaced) == (4, 0)


def test_a_worker_that_delivers_twice_first_has_its_older_chunk_replaced_not_learned_twice() -> None:
    stats = DeliveryStats()
    batches = list(WorkerBatches(deliveries([0, 0, 0, 1, 1, 0]), 3, 2, stats))
    # Worker 0's chunks 1 and 2 were replaced by its chunk 3; a batch never holds one worker twice.
    assert [b["x"][:, 0].tolist() for b in batches] == [[3, 3, 101, 101], [4, 4, 102, 102]]
    assert (stats.chunks, stats.chunks_replaced) == (4, 2)


def test_a_sync_collector_yields_whole_batches() -> None:
    stats = DeliveryStats()
    data = [TensorDict({"x": torch.arange(6)}, [6])] * 2
    assert [b.shape for b in WorkerBatches(data, 3, 1, stats)] == [torch.Size([2, 3])] * 2
    assert stats.chunks == 2


def test_an_untagged_chunk_fails_with_the_fix() -> None:
    with pytest.raises(RuntimeError, match="trainer.collector=sync"):
        worker_of(TensorDict({"x": torch.zeros(6)}, [6]))


def test_policy_lag_per_step_and_its_round_trip_through_checkpoint_counters() -> None:
    stats = DeliveryStats()
    data = TensorDict({keys.POLICY_VERSION: torch.tensor([[4, 4, 5], [5, 5, 5]])}, [2, 3])
    stats.add_lag(data, updates=5)  # lags 1, 1, 0 and 0, 0, 0
    stats.add_lag(TensorDict({keys.POLICY_VERSION: torch.tensor([[3]])}, [1, 1]), updates=6)  # lag 3
    assert (stats.lag_steps, stats.lag_sum, stats.lag_max) == (7, 5, 3)
    assert stats.summary()["policy_lag_mean"] == round(5 / 7, 4) and stats.summary()["policy_lag_max"] == 3
    assert DeliveryStats.from_counters(stats.counters()) == stats
    assert DeliveryStats.from_counters({}) == DeliveryStats()
    assert DeliveryStats().summary()["policy_lag_mean"] is None  # no versions read
