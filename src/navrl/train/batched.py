"""The ``batched`` trainer: many envs, TorchRL's multi-process collector, one learner (SPEC section 4).

The synchronous counterpart of A3C (A2C): ``num_workers`` collector processes,
each stepping ``envs_per_worker`` worlds as one ``BatchedMazeEnv``, deliver
``rows = num_workers * envs_per_worker`` non-overlapping chunks of
``chunk_len`` steps per batch (``frames_per_batch = rows * chunk_len``,
``split_trajs=False``). The collector keeps each env's TensorDict between
batches, so the LSTM state in ``recurrent_state_*`` (written by the policy
under ``"next"`` and moved to the root by the collector) runs on across chunk
boundaries and is zeroed by the primer at a reset, where ``InitTracker`` marks
``is_init``. The learner sees the batch as ``[rows, chunk_len]`` and applies the
same composed loss as A3C: one update per batch, the gradient norm clipped, the
optimiser's learning rate annealed linearly to zero.

With ``collector="async"`` (TorchRL's ``MultiAsyncCollector``) each worker starts
its next chunk as soon as it has delivered one, so collection runs while the
learner updates. An update takes one chunk from each worker (the same
``[rows, chunk_len]`` batch as ``sync``; :class:`~navrl.train.deliveries.WorkerBatches`):
a worker that delivers twice before the others has its older chunk replaced. The
workers apply new weights between two policy calls, so the chunks an update learns
from were collected partly by the learner's current policy and partly by earlier
ones; ``summary.json`` gives the measured lag (``policy_lag_mean``, ``policy_lag_max``)
and the chunks replaced. ``sync`` chunks are all the current policy's.

With ``device`` other than the CPU the learner is a copy of the agent on that
device: each batch moves there for the update, and the new parameters are copied
back into the CPU agent whose shared weights the collector workers act with.
"""

from __future__ import annotations

import contextlib
import copy
import logging
import os
from collections.abc import Iterable, Iterator
from functools import partial
from pathlib import Path
from typing import Any

import torch
from torchrl.collectors import MultiSyncCollector
from torchrl.weight_update import SharedMemWeightSyncScheme

from navrl.models import Agent
from navrl.objectives import CompositeLoss, make_loss
from navrl.train.config import TrainConfig
from navrl.train.deliveries import WorkerBatches, WorkerTaggedCollector
from navrl.train.optim import SharedRMSprop, SplitOptimizer, annealed_lr, set_lr
from navrl.train.run import (
    Run,
    build_agent,
    env_seed,
    loss_scalars,
    make_worker_env,
    record_episodes,
    resolve_workers,
)
from navrl.train.guard import NonFiniteLossError
from navrl.train.signals import WorkerFailure

logger = logging.getLogger(__name__)


def train_batched(cfg: TrainConfig, run_dir: str | Path) -> dict[str, Any]:
    """Trains ``cfg.agent`` on ``cfg.maze`` for ``cfg.total_steps`` agent steps; returns the summary.

    Resumes from ``run_dir``'s last checkpoint when there is one.
    """
    torch.manual_seed(cfg.seed)
    device = learner_device(cfg.device)
    agent, action_repeat = build_agent(cfg)
    learner = agent if device.type == "cpu" else copy.deepcopy(agent).to(device)
    loss = make_loss(learner, seed=cfg.seed, **cfg.loss)
    split = cfg.aux_update == "separate" and bool(loss.auxiliary)
    optimizer = make_optimizer(cfg, learner.parameters(), split=split)
    run = Run(run_dir, cfg, learner, optimizer, action_repeat=action_repeat, trainer="batched")
    if run.done:
        return run.finish()
    copy_parameters(learner, agent)  # a resumed learner's weights, for the workers

    T = cfg.chunk_len
    scale = T if cfg.loss_scale == "chunk_sum" else 1
    params = [p for p in learner.parameters() if p.requires_grad]
    workers = 1 if cfg.collector == "sync" else resolve_workers(cfg.num_workers)  # deliveries to a batch
    with run.stop:
        while not run.done and not run.stop.requested:
            agent.actor.version.fill_(run.updates)
            collector = make_collector(cfg, agent, stream=run.stream)
            # TorchRL leaves the trainer cpu_count - workers threads (at least one). A sync
            # collector's workers wait while the learner updates, so the update may use every core.
            threads = (os.cpu_count() or 1) if cfg.collector == "sync" else torch.get_num_threads()
            try:
                for data in WorkerBatches(collector, T, workers, run.deliveries):
                    run.deliveries.add_lag(data, run.updates)
                    with _threads(threads):
                        _update(run, cfg, data.to(device), loss, optimizer, params, scale)
                    if run.done or run.stop.requested:
                        break  # (Slurm's SIGTERM may have killed the workers: no weights to send them)
                    if _a_worker_died(collector):  # else the weight update would wait for its acknowledgement
                        raise RuntimeError("a collector worker died")
                    copy_parameters(learner, agent)
                    agent.actor.version.fill_(run.updates)
                    collector.update_policy_weights_()
                    run.maybe_checkpoint()
            except NonFiniteLossError:
                run.checkpoint()  # the skipped updates left the parameters finite
                raise
            except RuntimeError as err:
                if not _a_worker_died(collector):
                    raise
                if not run.worker_died(err):
                    if run.stop.requested:
                        break
                    raise WorkerFailure(f"collector workers kept dying ({err}); the checkpoint at "
                                        f"{run.agent_steps} agent steps is intact: rerun to resume") from err
            finally:
                collector.shutdown()
    if run.stop.requested:
        raise run.interrupted()
    return run.finish()


def _update(run: Run, cfg: TrainConfig, data: Any, loss: Any, optimizer: torch.optim.Optimizer,
            params: list[torch.nn.Parameter], scale: int) -> None:
    """One learner update on a ``[rows, T]`` batch; a non-finite one is skipped (:class:`NonFiniteGuard`)."""
    steps_before = run.agent_steps
    record_episodes(run, data, steps_before)
    run.advance(data.numel())
    lr = annealed_lr(cfg.lr, steps_before, cfg.total_steps) if cfg.anneal_lr else cfg.lr
    set_lr(optimizer, lr)
    losses = loss(data)
    optimizer.zero_grad(set_to_none=True)
    if isinstance(optimizer, SplitOptimizer):
        grad_norm = _split_step(run, cfg, losses, optimizer, params, scale)
    else:
        (CompositeLoss.total(losses) * scale).backward()
        grad_norm = torch.nn.utils.clip_grad_norm_(params, cfg.max_grad_norm)
        if run.guard.check(losses, grad_norm, run.agent_steps):
            optimizer.step()
            run.updates += 1
    optimizer.zero_grad(set_to_none=True)
    if run.updates % cfg.log_every == 0 or run.done:
        run.log({**loss_scalars(losses), "grad_norm": float(grad_norm), "lr": lr})


def _split_step(run: Run, cfg: TrainConfig, losses: Any, optimizer: SplitOptimizer,
                params: list[torch.nn.Parameter], scale: int) -> torch.Tensor:
    """An RL step and an auxiliary step, each clipped on its own; both skipped if either is not finite.

    Both gradients are taken before either step (a step changes the parameters the
    other backward pass needs). The auxiliary loss gives the policy and value heads no
    gradient, so its optimiser leaves them alone. Returns the larger of the two norms.
    """
    rl, aux = CompositeLoss.split(losses)
    steps = []
    for opt, term, retain in ((optimizer.rl, rl, True), (optimizer.aux, aux, False)):
        grads = torch.autograd.grad(term * scale, params, retain_graph=retain, allow_unused=True)
        used = [(p, g) for p, g in zip(params, grads) if g is not None]
        norm = torch.linalg.vector_norm(torch.stack([torch.linalg.vector_norm(g) for _, g in used]))
        factor = torch.clamp(cfg.max_grad_norm / (norm + 1e-6), max=1.0)  # as clip_grad_norm_ does
        steps.append((opt, [(p, g.mul_(factor)) for p, g in used], norm))
    grad_norm = torch.maximum(steps[0][2], steps[1][2])
    if run.guard.check(losses, grad_norm, run.agent_steps):
        for opt, used, _ in steps:
            for p in params:
                p.grad = None
            for p, g in used:
                p.grad = g
            opt.step()
        run.updates += 1
    return grad_norm


@contextlib.contextmanager
def _threads(n: int) -> Iterator[None]:
    """Torch's intra-op threads set to ``n`` for the block."""
    before = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def make_optimizer(cfg: TrainConfig, parameters: Iterable[torch.nn.Parameter], *,
                   split: bool = False) -> torch.optim.Optimizer | SplitOptimizer:
    """``trainer.optimizer``: Adam, or A3C's RMSProp (:class:`SharedRMSprop`), with the trainer's values.

    With ``split`` (``trainer.aux_update=separate`` on an agent with auxiliary losses),
    two of them, for the RL and the auxiliary losses (:class:`SplitOptimizer`).
    """
    if split:
        parameters = list(parameters)
        return SplitOptimizer(make_optimizer(cfg, parameters), make_optimizer(cfg, parameters))
    if cfg.optimizer == "adam":
        return torch.optim.Adam(parameters, lr=cfg.lr, eps=cfg.rmsprop_eps)
    return SharedRMSprop(parameters, lr=cfg.lr, alpha=cfg.rmsprop_alpha, eps=cfg.rmsprop_eps)


def _a_worker_died(collector: Any) -> bool:
    return any(p.exitcode not in (None, 0) for p in getattr(collector, "procs", ()))


def learner_device(name: str) -> torch.device:
    """The learner's device: ``"auto"`` is CUDA when available; an unavailable CUDA fails with the fix."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    device = torch.device(name)
    if device.type == "cuda" and not torch.cuda.is_available():
        raise RuntimeError(f"trainer.device={name}: this machine has no CUDA device torch can use "
                           f"(torch {torch.__version__}); use trainer.device=cpu or trainer.device=auto")
    return device


@torch.no_grad()
def copy_parameters(source: torch.nn.Module, target: torch.nn.Module) -> None:
    """Copies ``source``'s parameters and buffers into ``target``'s (in place; no-op when they are one module)."""
    if source is target:
        return
    targets = target.state_dict()
    for name, value in source.state_dict().items():
        targets[name].copy_(value)


def make_collector(cfg: TrainConfig, agent: Agent, *, stream: int = 0) -> MultiSyncCollector | WorkerTaggedCollector:
    """TorchRL's multi-process collector over ``num_workers`` x ``envs_per_worker`` training envs.

    A batch reshaped to ``[-1, cfg.chunk_len]`` is ``[rows, T]``: one row per env,
    consecutive batches continuing each env's trajectory (and LSTM state).

    Args:
        cfg: the run's configuration.
        agent: whose ``policy`` acts (workers keep a copy, refreshed by ``update_policy_weights_()``).
        stream: the run's (re)start count, which seeds the envs.
    """
    workers, per_worker, T = resolve_workers(cfg.num_workers), cfg.envs_per_worker, cfg.chunk_len
    transform = agent.make_transform()
    env_fns = [
        partial(make_worker_env, cfg.maze.name, env_seed(cfg.seed, stream, w * per_worker), cfg.env_kwargs(),
                transform, per_worker if per_worker > 1 else None)
        for w in range(workers)
    ]
    sync = cfg.collector == "sync"
    collector_cls = MultiSyncCollector if sync else WorkerTaggedCollector
    kwargs: dict[str, Any] = {"cat_results": "stack"} if sync else {}
    collector = collector_cls(
        env_fns,
        agent.actor,  # the lean collection policy: the same parameters and actions as agent.policy
        # Sync: one batch holds every worker's rows; async: one worker's rows.
        frames_per_batch=(workers if sync else 1) * per_worker * T,
        total_frames=-1,
        split_trajs=False,
        # Workers keep a private copy and take new weights at update_policy_weights_()
        # between two policy calls: each call reads one whole version (sync: one per chunk).
        weight_sync_schemes={"policy": SharedMemWeightSyncScheme(atomic=True)},
        **kwargs,
    )
    # TorchRL's seeding: each worker's envs, torch and numpy RNGs (the policy samples
    # with torch's), so that a run with the same seed repeats bit for bit.
    collector.set_seed(env_seed(cfg.seed, stream, 0))
    return collector
