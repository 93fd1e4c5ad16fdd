"""Core-milliseconds per agent step of each part of training: env, acting, learning.

Each part is timed on its own, in this process, with one thread (what a collector
worker and the ``batched`` learner get while the workers run: TorchRL's
``MultiSyncCollector`` gives the trainer ``cpu_count - workers`` threads, at least
one), on data a real collection produced:

- ``env``: one agent step of ``make_env`` with random actions (render, physics,
  labels, TorchRL's step), from the single-process env rate measured beside it;
- ``acting``: one call of the agent's collection policy (:class:`~navrl.models.actor.Actor`)
  on as many envs as one worker steps, divided by that number;
- ``learning``: one learner update (forward and backward of the composed loss,
  gradient clipping, the optimiser's step) on the trainer's ``[rows, chunk_len]``
  batch, divided by its agent steps.

Their sum is what one agent step must cost whatever the machinery, so ``cores /
sum`` bounds the training rate; the benchmark reports how close training gets.
"""

from __future__ import annotations

import statistics
import time
from typing import Any

import torch
from torchrl.collectors import Collector

import navrl
from navrl.models import make_agent
from navrl.objectives import CompositeLoss, make_loss
from navrl.train.batched import make_optimizer
from navrl.train.config import TrainConfig
from navrl.train.run import make_train_env, resolve_workers


def _median_seconds(fn, repeats: int) -> float:
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def training_batch(cfg: TrainConfig, agent: Any, rows: int) -> Any:
    """A ``[rows, chunk_len]`` batch that ``agent.actor`` collected on ``cfg``'s maze, as a trainer's update sees one.

    The second chunk of one collector: recurrent state and episodes already under way.
    """
    T = cfg.chunk_len
    env = make_train_env(cfg.maze.name, 0, cfg.env_kwargs(), agent.make_transform(),
                         num_envs=rows if rows > 1 else None)
    collector = Collector(env, agent.actor, frames_per_batch=rows * T, total_frames=-1, split_trajs=False)
    try:
        batches = iter(collector)
        next(batches)
        return next(batches).reshape(rows, T)
    finally:
        collector.shutdown()


def part_costs(cfg: TrainConfig, *, env_agent_steps_per_s: float, repeats: int = 20) -> dict[str, Any]:
    """Core-ms per agent step of acting and learning for ``cfg``'s trainer, beside the env's.

    Args:
        cfg: the training configuration (agent, maze, chunk length, workers, envs per worker).
        env_agent_steps_per_s: the raw single-process env rate measured in the same run.
        repeats: timed calls of each part (medians).

    Returns:
        ``env_ms``, ``acting_ms``, ``learning_ms`` (core-ms per agent step), their
        ``sum_ms``, the ``acting_batch`` and ``learning_rows`` they were timed at,
        and ``bound_agent_steps_per_s`` = cores / sum.
    """
    batched = cfg.trainer == "batched"
    per_worker = cfg.envs_per_worker if batched else 1
    rows = resolve_workers(cfg.num_workers) * per_worker if batched else 1
    T = cfg.chunk_len
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        probe = navrl.make_env(cfg.maze.name, seed=0, **cfg.env_kwargs())  # specs only: never stepped
        agent = make_agent(cfg.agent.name, probe, **cfg.agent.options)
        probe.close()
        data = training_batch(cfg, agent, rows)
        steps = data[:per_worker, T // 2].select(*agent.actor.in_keys).clone()
        with torch.no_grad():
            acting_s = _median_seconds(lambda: agent.actor(steps.clone()), repeats)

        loss = make_loss(agent, seed=cfg.seed, **cfg.loss)
        params = [p for p in agent.parameters() if p.requires_grad]
        optimizer = make_optimizer(cfg, params)
        scale = T if cfg.loss_scale == "chunk_sum" else 1

        def update() -> None:
            optimizer.zero_grad(set_to_none=True)
            (CompositeLoss.total(loss(data)) * scale).backward()
            torch.nn.utils.clip_grad_norm_(params, cfg.max_grad_norm)
            optimizer.step()

        learning_s = _median_seconds(update, max(3, repeats // 4))
    finally:
        torch.set_num_threads(threads)
    env_ms = 1000.0 / env_agent_steps_per_s
    acting_ms = 1000.0 * acting_s / per_worker
    learning_ms = 1000.0 * learning_s / (rows * T)
    total = env_ms + acting_ms + learning_ms
    cores = torch.multiprocessing.cpu_count()
    return {
        "env_ms": round(env_ms, 3), "acting_ms": round(acting_ms, 3), "learning_ms": round(learning_ms, 3),
        "sum_ms": round(total, 3), "acting_batch": per_worker, "learning_rows": rows, "cores": cores,
        "bound_agent_steps_per_s": round(1000.0 * cores / total, 1),
    }

