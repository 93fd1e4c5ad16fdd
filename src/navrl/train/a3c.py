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

Nothing a worker touches is guarded by a lock, so that a worker killed at any
instant (an OOM kill, a segfault in rendering) cannot leave one held: each
worker counts its own steps and updates in its slot of a shared array (the
global count is their sum; workers may overshoot the budget by up to one chunk
each), reports through its own pipe, and reads the stop flag from a raw shared
byte. The parent notices a dead worker by its exit code, starts a new process
for that rank with re-seeded envs (up to ``trainer.max_worker_restarts`` times
in a run), and otherwise stops with a checkpoint.
"""

from __future__ import annotations

import logging
import pickle
import traceback
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

import torch
import torch.multiprocessing as mp
from torchrl.collectors import Collector

from navrl.models import Agent, make_agent
from navrl.objectives import CompositeLoss, make_loss
from navrl.train.config import TrainConfig
from navrl.train.guard import NonFiniteGuard, NonFiniteLossError, first_nonfinite
from navrl.train.optim import SharedRMSprop, annealed_lr, set_lr
from navrl.train.run import EPISODE_RETURN, Run, build_agent, env_seed, loss_scalars, make_train_env, resolve_workers
from navrl.train.signals import WorkerFailure, prepare_worker_process

logger = logging.getLogger(__name__)

_POLL_S = 0.5
_JOIN_S = 30.0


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

    workers = _Workers(cfg, agent, stats, base_steps=run.agent_steps, base_updates=run.updates)
    failure: BaseException | None = None
    with run.stop:
        try:
            for rank in range(workers.n):
                workers.start(rank, run.stream)
            while not workers.all_finished and failure is None and not run.stop.requested:
                failure = _handle(run, workers.receive(_POLL_S))
                workers.sync(run)
                for rank, exitcode in workers.dead() if failure is None else ():
                    err = RuntimeError(f"a3c worker {rank} died with exit code {exitcode}")
                    if run.worker_died(err):
                        workers.start(rank, run.stream)
                    elif not run.stop.requested:
                        failure = WorkerFailure(f"a3c workers kept dying ({err}); the checkpoint at "
                                                f"{run.agent_steps} agent steps is intact: rerun to resume")
                if run.done:
                    workers.stop()  # they finish their chunk and report done
                elif failure is None:
                    run.maybe_checkpoint()
        finally:
            workers.stop()
            workers.join()
        _handle(run, workers.receive(0.0))  # episodes reported after the last poll
        workers.sync(run)
    if failure is not None:
        run.checkpoint()  # skipped and failed updates left the shared parameters as they were
        raise failure
    if run.stop.requested:
        raise run.interrupted()
    return run.finish()


def _handle(run: Run, messages: list[tuple[int, str, Any]]) -> BaseException | None:
    """Applies the workers' reports to the run; returns the failure one of them reported, if any."""
    failure = None
    for rank, kind, payload in messages:
        if kind == "episode":
            run.add_episode(*payload)
        elif kind == "log":
            run.log(payload)
        elif kind == "skipped":
            run.guard.skipped += 1
            logger.warning("a3c worker %d skipped an update with a non-finite %s", rank, payload)
        elif kind == "nonfinite":  # the last skipped update, the limit-th in a row
            run.guard.skipped += 1
            failure = failure or NonFiniteLossError(*payload)
        elif kind == "error":
            failure = failure or RuntimeError(f"a3c worker {rank} failed:\n{payload}")
    return failure


class _Workers:
    """The worker processes of one A3C run: start, receive reports, notice deaths, stop."""

    def __init__(self, cfg: TrainConfig, agent: Agent, stats: list[dict[str, torch.Tensor]],
                 *, base_steps: int, base_updates: int) -> None:
        self.cfg, self.agent, self.stats = cfg, agent, stats
        self.n = resolve_workers(cfg.num_workers)
        self._ctx = mp.get_context("spawn")
        self.base_steps, self.base_updates = base_steps, base_updates
        self.steps = self._ctx.Array("q", self.n, lock=False)  # agent steps each rank took since this start
        self.updates = self._ctx.Array("q", self.n, lock=False)
        self._stop = self._ctx.Value("b", 0, lock=False)
        self.procs: dict[int, Any] = {}
        self.readers: dict[int, Connection] = {}
        self.finished: set[int] = set()

    def start(self, rank: int, stream: int) -> None:
        """A (new) process for ``rank``, its envs seeded by ``stream``."""
        reader, writer = self._ctx.Pipe(duplex=False)
        proc = self._ctx.Process(
            target=_worker, name=f"navrl-a3c-{rank}", daemon=True,
            args=(rank, stream, self.cfg, self.agent, self.stats, self.base_steps, self.steps, self.updates,
                  writer, self._stop))
        proc.start()
        writer.close()  # the parent keeps only the reading end: a dead worker's pipe reads EOF
        self.procs[rank], self.readers[rank] = proc, reader

    @property
    def all_finished(self) -> bool:
        return len(self.finished) == self.n

    def receive(self, timeout: float) -> list[tuple[int, str, Any]]:
        """Every report waiting (after up to ``timeout`` s for the first), as ``(rank, kind, payload)``."""
        out: list[tuple[int, str, Any]] = []
        if not self.readers:
            return out
        ready = wait(list(self.readers.values()), timeout)
        for rank, reader in list(self.readers.items()):
            if reader not in ready:
                continue
            try:
                while reader.poll():
                    kind, payload = reader.recv()
                    out.append((rank, kind, payload))
                    if kind in ("done", "error"):  # an error report is the worker's last word
                        self.finished.add(rank)
            except (EOFError, OSError, pickle.UnpicklingError):  # exited, or killed halfway through a report
                reader.close()
                del self.readers[rank]
        return out

    def dead(self) -> list[tuple[int, int]]:
        """``(rank, exit code)`` of each worker that ended without reporting done."""
        out = []
        for rank, proc in self.procs.items():
            if rank not in self.finished and proc.exitcode is not None and rank not in self.readers:
                out.append((rank, proc.exitcode))
        for rank, _ in out:
            del self.procs[rank]
        return out

    def sync(self, run: Run) -> None:
        """The run's counters from the workers' slots."""
        run.advance(self.base_steps + sum(self.steps) - run.agent_steps)
        run.updates = self.base_updates + sum(self.updates)

    def stop(self) -> None:
        self._stop.value = 1

    def join(self) -> None:
        for proc in self.procs.values():
            proc.join(timeout=_JOIN_S)
            if proc.is_alive():
                logger.warning("a3c worker %s did not stop within %.0f s; killing it", proc.name, _JOIN_S)
                proc.kill()
                proc.join()


def _worker(rank: int, stream: int, cfg: TrainConfig, shared: Agent, stats: list[dict[str, torch.Tensor]],
            base_steps: int, steps: Any, updates: Any, conn: Connection, stop: Any) -> None:
    """One A3C worker: collect a chunk, compute gradients locally, apply them to the shared parameters."""
    prepare_worker_process(ignore_sigterm=True)  # the parent stops us, after its checkpoint
    try:
        torch.set_num_threads(1)  # several workers per core pair; see docs/agents.md "Speed"
        torch.manual_seed(env_seed(cfg.seed, stream, 10_000 + rank))
        optimizer = SharedRMSprop(shared.parameters(), lr=cfg.lr, alpha=cfg.rmsprop_alpha, eps=cfg.rmsprop_eps)
        for p, state in zip(shared.parameters(), stats):
            optimizer.state[p] = state  # the parent's shared statistics
        env = make_train_env(cfg.maze.name, env_seed(cfg.seed, stream, rank), cfg.env_kwargs(),
                             shared.make_transform())
        local = make_agent(cfg.agent.name, env, **cfg.agent.options)
        local.load_state_dict(shared.state_dict())
        loss = make_loss(local, seed=cfg.seed + rank, **cfg.loss)
        guard = NonFiniteGuard(cfg.max_nonfinite_updates)
        T = cfg.chunk_len
        collector = Collector(env, local.actor, frames_per_batch=T, total_frames=-1, split_trajs=False)
        local_params = list(local.parameters())
        shared_params = list(shared.parameters())
        scale = T if cfg.loss_scale == "chunk_sum" else 1
        for data in collector:
            before = base_steps + sum(steps)  # global agent steps before this chunk
            if before >= cfg.total_steps or stop.value:
                break
            steps[rank] += T
            done = data.get(("next", "done")).squeeze(-1)
            for t in done.nonzero().flatten().tolist():
                conn.send(("episode", (before + t + 1, float(data.get(("next", EPISODE_RETURN))[t]))))

            lr = annealed_lr(cfg.lr, before, cfg.total_steps) if cfg.anneal_lr else cfg.lr
            set_lr(optimizer, lr)
            losses = loss(data.unsqueeze(0))  # [1, T]
            local.zero_grad(set_to_none=True)
            (CompositeLoss.total(losses) * scale).backward()
            grad_norm = torch.nn.utils.clip_grad_norm_(local_params, cfg.max_grad_norm)
            try:
                apply = guard.check(losses, grad_norm, before + T)
            except NonFiniteLossError as err:
                conn.send(("nonfinite", (err.term, err.in_a_row, err.agent_steps)))
                break
            if apply:
                for ps, pl in zip(shared_params, local_params):
                    ps.grad = pl.grad
                optimizer.step()  # Hogwild: no lock around the shared parameters
                updates[rank] += 1
            else:
                conn.send(("skipped", first_nonfinite(losses, grad_norm)))
            # A3C: start the next chunk from the shared parameters. The collector
            # acts with local.actor, whose parameters these are (copied in place).
            with torch.no_grad():
                for ps, pl in zip(shared_params, local_params):
                    pl.copy_(ps)
            if apply and updates[rank] % cfg.log_every == 0:
                conn.send(("log", {**loss_scalars(losses), "grad_norm": float(grad_norm), "lr": lr}))
        collector.shutdown()
        conn.send(("done", None))
    except Exception:  # reported to the parent, which stops the run with a checkpoint
        conn.send(("error", traceback.format_exc()))
    finally:
        conn.close()
