"""The ``a3c`` trainer: asynchronous advantage actor-critic with Hogwild updates (paper appendix B).

"Within each thread of the asynchronous training environment, the agent plays
on its own episode of the game environment ... and they add gradients to the
shared parameter vector as they arrive" (appendix B; Mnih et al., 2016,
Algorithm S3). Here a thread is a process (``torch.multiprocessing``, spawn):

- the parent builds the agent, moves its parameters and the RMSProp statistics
  to shared memory, and keeps the counters, the learning curve, the logger and
  the checkpoints;
- each of ``num_workers`` workers (default: the CPU count; the paper used 16)
  owns an env and a TorchRL :class:`~torchrl.collectors.Collector` over a local
  copy of the policy that collects non-overlapping chunks of ``chunk_len``
  steps, the recurrent state running on across chunks within an episode. Per
  chunk the worker computes the composed loss on its local copy, clips the
  gradient norm, hands the gradients to the shared parameters, takes a
  :class:`~navrl.train.optim.SharedRMSprop` step on them (no lock: Hogwild) and
  copies the shared parameters back into its local copy before the next chunk.

The learning rate is annealed linearly to zero with the global count of agent
steps, shared by all workers.
"""

from __future__ import annotations

import logging
import queue as queue_mod
import traceback
from pathlib import Path
from typing import Any

import torch
import torch.multiprocessing as mp
from torchrl.collectors import Collector

from navrl.models import Agent, make_agent
from navrl.objectives import CompositeLoss, make_loss
from navrl.train.config import TrainConfig
from navrl.train.optim import SharedRMSprop, annealed_lr, set_lr
from navrl.train.run import EPISODE_RETURN, Run, build_agent, env_seed, loss_scalars, make_train_env, resolve_workers

logger = logging.getLogger(__name__)

_POLL_S = 0.5


def train_a3c(cfg: TrainConfig, run_dir: str | Path) -> dict[str, Any]:
    """Trains with ``num_workers`` asynchronous workers; returns the summary. Resumes from ``run_dir``."""
    torch.manual_seed(cfg.seed)
    agent, action_repeat = build_agent(cfg)
    optimizer = SharedRMSprop(agent.parameters(), lr=cfg.lr, alpha=cfg.rmsprop_alpha, eps=cfg.rmsprop_eps)
    run = Run(run_dir, cfg, agent, optimizer, action_repeat=action_repeat, trainer="a3c")
    if run.done:
        return run.finish()
    # After a resume: load_state_dict replaced the optimiser's state tensors.
    agent.share_memory()
    optimizer.share_memory()
    stats = [optimizer.state[p] for p in agent.parameters()]

    ctx = mp.get_context("spawn")
    steps = ctx.Value("q", run.agent_steps)
    updates = ctx.Value("q", run.updates)
    messages = ctx.Queue()
    stop = ctx.Event()
    n = resolve_workers(cfg.num_workers)
    procs = [
        ctx.Process(target=_worker, name=f"navrl-a3c-{rank}", daemon=True,
                    args=(rank, cfg, agent, stats, steps, updates, messages, stop, run.stream))
        for rank in range(n)
    ]
    for p in procs:
        p.start()
    finished: set[int] = set()
    try:
        while len(finished) < n:
            try:
                kind, rank, payload = messages.get(timeout=_POLL_S)
            except queue_mod.Empty:
                kind = None
            if kind == "episode":
                run.add_episode(*payload)
            elif kind == "log":
                run.log(payload)
            elif kind == "done":
                finished.add(rank)
            elif kind == "error":
                raise RuntimeError(f"a3c worker {rank} failed:\n{payload}")
            run.advance(steps.value - run.agent_steps)
            run.updates = updates.value
            if run.done:
                stop.set()
            else:
                run.maybe_checkpoint()
            dead = [p for i, p in enumerate(procs) if i not in finished and not p.is_alive() and p.exitcode]
            if dead:
                raise RuntimeError(f"a3c worker {dead[0].name} died with exit code {dead[0].exitcode}")
    finally:
        stop.set()
        for p in procs:
            p.join(timeout=30)
            if p.is_alive():
                p.terminate()
    # Episodes reported after the last poll.
    while True:
        try:
            kind, rank, payload = messages.get_nowait()
        except queue_mod.Empty:
            break
        if kind == "episode":
            run.add_episode(*payload)
    return run.finish()


def _worker(rank: int, cfg: TrainConfig, shared: Agent, stats: list[dict[str, torch.Tensor]],
            steps: Any, updates: Any, messages: Any, stop: Any, stream: int) -> None:
    """One A3C worker: collect a chunk, compute gradients locally, apply them to the shared parameters."""
    try:
        torch.set_num_threads(1)  # several workers per core pair; see docs/agents.md "Speed"
        torch.manual_seed(env_seed(cfg.seed, stream, 10_000 + rank))
        optimizer = SharedRMSprop(shared.parameters(), lr=cfg.lr, alpha=cfg.rmsprop_alpha, eps=cfg.rmsprop_eps)
        for p, state in zip(shared.parameters(), stats):
            optimizer.state[p] = state  # the parent's shared statistics
        env = make_train_env(cfg.maze.name, env_seed(cfg.seed, stream, rank), cfg.maze.kwargs(),
                             shared.make_transform())
        local = make_agent(cfg.agent.name, env, **cfg.agent.options)
        local.load_state_dict(shared.state_dict())
        loss = make_loss(local, seed=cfg.seed + rank, **cfg.loss)
        T = cfg.chunk_len
        collector = Collector(env, local.policy, frames_per_batch=T, total_frames=-1, split_trajs=False)
        local_params = list(local.parameters())
        shared_params = list(shared.parameters())
        scale = T if cfg.loss_scale == "chunk_sum" else 1
        for data in collector:
            with steps.get_lock():
                before = steps.value
                if before >= cfg.total_steps or stop.is_set():
                    break
                steps.value = before + T
            done = data.get(("next", "done")).squeeze(-1)
            for t in done.nonzero().flatten().tolist():
                ret = float(data.get(("next", EPISODE_RETURN))[t])
                messages.put(("episode", rank, (before + t + 1, ret)))

            lr = annealed_lr(cfg.lr, before, cfg.total_steps) if cfg.anneal_lr else cfg.lr
            set_lr(optimizer, lr)
            losses = loss(data.unsqueeze(0))  # [1, T]
            local.zero_grad(set_to_none=True)
            (CompositeLoss.total(losses) * scale).backward()
            grad_norm = torch.nn.utils.clip_grad_norm_(local_params, cfg.max_grad_norm)
            for ps, pl in zip(shared_params, local_params):
                ps.grad = pl.grad
            optimizer.step()  # Hogwild: no lock around the shared parameters
            with updates.get_lock():
                updates.value += 1
                n_updates = updates.value
            # A3C: start the next chunk from the shared parameters. The collector
            # acts with local.policy, whose parameters these are (copied in place).
            with torch.no_grad():
                for ps, pl in zip(shared_params, local_params):
                    pl.copy_(ps)
            if n_updates % cfg.log_every == 0:
                messages.put(("log", rank, {**loss_scalars(losses), "grad_norm": float(grad_norm), "lr": lr}))
        collector.shutdown()
        messages.put(("done", rank, None))
    except Exception:  # reported to the parent, which stops the run
        messages.put(("error", rank, traceback.format_exc()))
