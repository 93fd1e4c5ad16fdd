"""``navrl-bench env``: agent steps per second of the maze env, and where the time goes.

One agent step is what training pays for: 4 physics-and-reward env steps, one 84 x 84
RGB render, 64 depth rays, every label, and TorchRL's ``step_and_maybe_reset``.
Actions are uniform-random. Rates are medians over repeats; the two-process figure
runs two envs in two processes at the same time and sums their rates.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import statistics
import time

import mujoco
import torch
from tensordict import TensorDict

import navrl
from navrl import keys


def _make(maze: str, seed: int, width: int, height: int):
    env = navrl.make_env(maze, seed=seed, width=width, height=height)
    td = env.reset()
    actions = torch.randint(0, 8, (100_000,), generator=torch.Generator().manual_seed(seed))
    return env, td, actions


def steps_per_second(maze: str, steps: int, *, seed: int = 0, width: int = 84, height: int = 84,
                     warmup: int = 100) -> float:
    """Agent steps per second of ``step_and_maybe_reset`` with random actions."""
    env, td, actions = _make(maze, seed, width, height)
    for i in range(warmup):
        td.set(keys.ACTION, actions[i])
        _, td = env.step_and_maybe_reset(td)
    start = time.perf_counter()
    for i in range(steps):
        td.set(keys.ACTION, actions[warmup + i])
        _, td = env.step_and_maybe_reset(td)
    rate = steps / (time.perf_counter() - start)
    env.close()
    return rate


def breakdown(maze: str, steps: int, *, width: int = 84, height: int = 84) -> dict[str, float]:
    """Milliseconds per agent step in each part, each part timed on its own."""
    env, td, actions = _make(maze, 0, width, height)
    x, y, yaw = env.pose

    def timed(fn) -> float:
        fn(0)
        start = time.perf_counter()
        for i in range(steps):
            fn(i)
        return (time.perf_counter() - start) / steps * 1e3

    def full(i):
        nonlocal td
        td.set(keys.ACTION, actions[i])
        _, td = env.step_and_maybe_reset(td)

    n_physics = env.config.action_repeat * env.config.substeps
    one = TensorDict({keys.ACTION: torch.tensor(4)}, batch_size=())
    parts = {
        "total": timed(full),
        "env_step_body": timed(lambda i: env._step(one)),
        "render": timed(lambda i: env._render()),
        "depth_rays": timed(lambda i: env.depth_at(x, y, yaw)),
        "physics": timed(lambda i: [mujoco.mj_step(env.model, env.data) for _ in range(n_physics)]),
        "rewards": timed(lambda i: [env._collect() for _ in range(env.config.action_repeat)]),
    }
    parts["torchrl_step_overhead"] = parts["total"] - parts["env_step_body"]
    parts["observation_assembly"] = parts["env_step_body"] - sum(
        parts[k] for k in ("render", "depth_rays", "physics", "rewards"))
    env.close()
    return {k: round(v, 4) for k, v in parts.items()}


def _worker(maze: str, steps: int, seed: int, width: int, height: int, barrier, queue) -> None:
    barrier.wait()
    queue.put(steps_per_second(maze, steps, seed=seed, width=width, height=height))


def parallel_steps_per_second(maze: str, steps: int, processes: int, *, width: int = 84,
                              height: int = 84) -> float:
    """Summed agent steps per second of ``processes`` envs stepping at once."""
    ctx = mp.get_context("spawn")
    barrier, queue = ctx.Barrier(processes), ctx.Queue()
    procs = [ctx.Process(target=_worker, args=(maze, steps, seed, width, height, barrier, queue))
             for seed in range(processes)]
    for p in procs:
        p.start()
    rates = [queue.get(timeout=600) for _ in procs]
    for p in procs:
        p.join()
    return sum(rates)


def run(mazes: tuple[str, ...] = ("static_small", "static_large"), *, steps: int = 2000, repeats: int = 5,
        width: int = 84, height: int = 84) -> dict:
    """The env benchmark: per-maze single-process median, two-process scaling, breakdown."""
    result: dict = {"width": width, "height": height, "steps": steps, "repeats": repeats, "mazes": {}}
    for maze in mazes:
        single = [steps_per_second(maze, steps, seed=r, width=width, height=height) for r in range(repeats)]
        double = [parallel_steps_per_second(maze, steps, 2, width=width, height=height)
                  for _ in range(max(1, math.ceil(repeats / 2)))]
        result["mazes"][maze] = {
            "agent_steps_per_s": round(statistics.median(single), 1),
            "runs": [round(r, 1) for r in single],
            "two_process_agent_steps_per_s": round(statistics.median(double), 1),
            "two_process_scaling": round(statistics.median(double) / statistics.median(single), 3),
            "ms_per_agent_step": breakdown(maze, min(steps, 1000), width=width, height=height),
        }
    return result
