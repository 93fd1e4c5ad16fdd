"""``navrl-bench train``: end-to-end agent steps per second of training, beside the raw env rate.

For each trainer the benchmark trains with the configuration ``navrl-train
trainer=<name> maze=<maze>`` composes from the shipped Hydra tree (``navrl.conf``),
at the given resolution, with the TorchRL logger and the progress bar off, in a
temporary run directory. The targets: a training rate of at least 0.42 of the raw
env rate on the same cores, and at least 0.8 of the bound that the parts' costs put
on it (below); the ratios are reported, not asserted.

What is timed. A run's ``wall_s`` (``summary.json``) counts from the end of
:class:`~navrl.train.run.Run`'s construction to the end of the run, so it includes
fixed costs that do not grow with the budget: spawning the collector or A3C worker
processes, building their envs and agents, filling the pipeline, the last update and
the final checkpoint. To leave those out, each repeat trains twice, with budgets
``B`` and ``2B`` agent steps, and the steady-state rate is the difference of the two
runs' agent steps over the difference of their ``wall_s``. The fixed cost is then
``wall_s(B) - agent_steps(B) / rate``, reported as ``start_up_s``.

The raw env rate is measured in the same repeat with
:func:`navrl.bench.env.parallel_steps_per_second`, in as many processes as the
trainer steps envs in (``batched``: its collector workers; ``a3c``: its workers,
the CPU count by default), and with :func:`navrl.bench.env.steps_per_second` in one
process. It is the bare ``make_env`` env with random actions: the agent's
transforms, acting and learning are what training adds.

Each repeat also times the parts on their own (:mod:`navrl.bench.costs`): core-ms
per agent step of the env, of acting and of a learner update, and the bound
``cores / sum`` they put on the training rate; ``of_bound`` is the training rate
over that bound (medians over the repeats).
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import tempfile
from typing import Any

import torch

from navrl.bench.costs import part_costs
from navrl.bench.env import parallel_steps_per_second, steps_per_second
from navrl.train import TrainConfig, compose, train
from navrl.train.run import resolve_workers


def train_config(trainer: str, *, maze: str = "tiny", width: int = 84, height: int = 84,
                 steps: int = 4000, overrides: tuple[str, ...] = ()) -> TrainConfig:
    """The :class:`TrainConfig` that ``navrl-train trainer=<trainer> maze=<maze>`` composes, for the benchmark.

    Args:
        trainer: ``"batched"`` or ``"a3c"`` (a ``conf/trainer`` entry).
        maze: a ``conf/maze`` entry.
        width, height: the camera's resolution.
        steps: the budget, in agent steps.
        overrides: further ``navrl-train`` overrides (``trainer.device=cuda``, ...).

    Returns:
        The composed configuration with ``logger=none`` and ``progress=false``;
        everything else is the shipped defaults.
    """
    args = [f"trainer={trainer}", f"maze={maze}", f"maze.options.width={width}", f"maze.options.height={height}",
            f"trainer.total_steps={steps}", "logger=none", "progress=false", *overrides]
    return compose(args)


def _train(cfg: TrainConfig) -> tuple[int, float]:
    with tempfile.TemporaryDirectory(prefix="navrl-bench-train-") as run_dir:
        summary = train(cfg, run_dir)
    return summary["agent_steps"], summary["wall_s"]


def training_steps_per_second(cfg: TrainConfig) -> dict[str, float]:
    """Steady-state agent steps per second of training with ``cfg``, start-up excluded.

    Trains ``cfg.total_steps`` (``B``) and then ``2B`` agent steps, each in a fresh
    temporary run directory.

    Returns:
        ``agent_steps_per_s``: the two runs' difference in agent steps over their
        difference in ``wall_s``; ``start_up_s``: the ``B`` run's ``wall_s`` less its
        steps at that rate; ``with_start_up_agent_steps_per_s``: the ``2B`` run's
        agent steps over its ``wall_s`` (what ``summary.json`` alone would suggest).

    Raises:
        RuntimeError: when the ``2B`` run took no longer than the ``B`` run (the budget
            is too small to tell steady state from start-up).
    """
    short_steps, short_s = _train(cfg)
    long_steps, long_s = _train(dataclasses.replace(cfg, total_steps=2 * cfg.total_steps))
    if long_s <= short_s or long_steps <= short_steps:
        raise RuntimeError(f"{cfg.trainer}: {long_steps} steps took {long_s:.2f} s, {short_steps} took "
                           f"{short_s:.2f} s; raise the budget to separate steady state from start-up")
    rate = (long_steps - short_steps) / (long_s - short_s)
    return {"agent_steps_per_s": rate, "start_up_s": short_s - short_steps / rate,
            "with_start_up_agent_steps_per_s": long_steps / long_s}


def env_processes(cfg: TrainConfig) -> int:
    """How many processes ``cfg``'s trainer steps envs in (collector workers, or A3C workers)."""
    return resolve_workers(cfg.num_workers)


def _median(values: list[float]) -> float:
    return round(statistics.median(values), 1)


def run(trainers: tuple[str, ...] = ("batched", "a3c"), *, maze: str = "tiny", steps: int = 4000,
        repeats: int = 3, width: int = 84, height: int = 84, overrides: tuple[str, ...] = ()) -> dict:
    """The training benchmark: per trainer, steady-state training rate, env rate on as many processes, ratio.

    Args:
        trainers: ``conf/trainer`` entries.
        maze: a ``conf/maze`` entry.
        steps: the budget ``B`` of the shorter training run (the longer runs ``2B``); also
            the agent steps each process takes when measuring the raw env rate.
        repeats: repeats of everything; rates are medians over them.
        width, height: the camera's resolution.
        overrides: further ``navrl-train`` overrides for every trainer.

    Returns:
        A JSON-serialisable dict: the settings, ``cpu_count``, ``torch_threads`` (this
        process's, before training), the single-process env rate, the env rate per
        process count, and per trainer its env processes, rates of every repeat, their
        median and ``ratio`` (median training rate / median env rate on as many processes).
    """
    configs = {name: train_config(name, maze=maze, width=width, height=height, steps=steps, overrides=overrides)
               for name in trainers}
    processes = sorted({env_processes(cfg) for cfg in configs.values()})
    result: dict = {"maze": maze, "width": width, "height": height, "steps": steps, "repeats": repeats,
                    "overrides": list(overrides),
                    "cpu_count": os.cpu_count(), "torch_threads": torch.get_num_threads(),
                    "timed": "steady state: (agent_steps(2B) - agent_steps(B)) / (wall_s(2B) - wall_s(B))"}
    single: list[float] = []
    parallel: dict[int, list[float]] = {n: [] for n in processes}
    runs: dict[str, list[dict[str, float]]] = {name: [] for name in trainers}
    parts: dict[str, list[dict[str, Any]]] = {name: [] for name in trainers}
    for repeat in range(repeats):
        single.append(steps_per_second(maze, steps, seed=repeat, width=width, height=height))
        for n in processes:
            parallel[n].append(parallel_steps_per_second(maze, steps, n, width=width, height=height))
        for name, cfg in configs.items():
            runs[name].append(training_steps_per_second(cfg))
            parts[name].append(part_costs(cfg, env_agent_steps_per_s=single[-1]))
    result["env"] = {
        "agent_steps_per_s": _median(single),
        "runs": [round(r, 1) for r in single],
        "processes": {str(n): {"agent_steps_per_s": _median(rates), "runs": [round(r, 1) for r in rates]}
                      for n, rates in parallel.items()},
    }
    result["trainers"] = {}
    for name, cfg in configs.items():
        n = env_processes(cfg)
        rate = statistics.median(r["agent_steps_per_s"] for r in runs[name])
        env_rate = statistics.median(parallel[n])
        costs = {k: round(statistics.median(p[k] for p in parts[name]), 3)
                 for k in ("env_ms", "acting_ms", "learning_ms", "sum_ms", "bound_agent_steps_per_s")}
        result["trainers"][name] = {
            "agent": cfg.agent.name,
            "env_processes": n,
            "envs_per_process": cfg.envs_per_worker if cfg.trainer == "batched" else 1,
            "chunk_len": cfg.chunk_len,
            "agent_steps_per_s": round(rate, 1),
            "runs": [round(r["agent_steps_per_s"], 1) for r in runs[name]],
            "start_up_s": [round(r["start_up_s"], 2) for r in runs[name]],
            "with_start_up_agent_steps_per_s": [round(r["with_start_up_agent_steps_per_s"], 1) for r in runs[name]],
            "env_agent_steps_per_s": round(env_rate, 1),
            "ratio": round(rate / env_rate, 3),
            "collector": cfg.collector if cfg.trainer == "batched" else None,
            "core_ms_per_agent_step": costs,
            "of_bound": round(rate / costs["bound_agent_steps_per_s"], 3),
            "parts_runs": parts[name],
        }
    return result
