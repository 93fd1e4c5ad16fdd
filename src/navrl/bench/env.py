"""``navrl-bench env``: agent steps per second of the maze env, and where the time goes.

One agent step is what training pays for: 4 physics-and-reward env steps, one 84 x 84
RGB render (with the culling rays, which also give the depth targets), every label,
and TorchRL's ``step_and_maybe_reset``.
Actions are uniform-random. Rates are medians over repeats; the two-process figure
runs two envs in two processes at the same time and sums their rates. ``depth_image``
times the same steps with the RGBD agent's depth image rendered as well, taking turns
with the plain env.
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


def _make(maze: str, seed: int, width: int, height: int, depth_image: bool = False):
    env = navrl.make_env(maze, seed=seed, width=width, height=height, depth_image=depth_image)
    td = env.reset()
    actions = torch.randint(0, 8, (100_000,), generator=torch.Generator().manual_seed(seed))
    return env, td, actions


def steps_per_second(maze: str, steps: int, *, seed: int = 0, width: int = 84, height: int = 84,
                     warmup: int = 100, depth_image: bool = False) -> float:
    """Agent steps per second of ``step_and_maybe_reset`` with random actions."""
    env, td, actions = _make(maze, seed, width, height, depth_image)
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
    """Milliseconds per agent step in each part, each part timed on its own.

    ``total`` and ``env_step_body`` step with random actions; the other parts are
    timed at the poses of that rollout (set before each timing, untimed), so renders
    see what a trajectory sees. ``render`` includes ``culling`` (the camera's rays,
    which measure the depth targets' walls too).
    """
    env, td, actions = _make(maze, 0, width, height)
    poses = []

    def timed(*fns) -> list[float]:
        """Each function's mean time over ``steps`` calls, the functions taking turns (same machine spells)."""
        totals = [0.0] * len(fns)
        for fn in fns:
            fn(0)
        for i in range(steps):
            for k, fn in enumerate(fns):
                start = time.perf_counter()
                fn(i)
                totals[k] += time.perf_counter() - start
        return [t / steps * 1e3 for t in totals]

    def at_poses(fn) -> float:
        total = 0.0
        for qpos in poses:
            env.data.qpos[:] = qpos
            mujoco.mj_forward(env.model, env.data)
            start = time.perf_counter()
            fn()
            total += time.perf_counter() - start
        return total / len(poses) * 1e3

    def full(i):
        nonlocal td
        td.set(keys.ACTION, actions[i])
        _, td = env.step_and_maybe_reset(td)
        poses.append(env.data.qpos.copy())

    def body(i):
        env._step(TensorDict({keys.ACTION: actions[steps + i]}, batch_size=()))

    n_physics = env.config.action_repeat * env.config.substeps
    total, step_body = timed(full, body)
    parts = {"total": total, "env_step_body": step_body}
    env._render()
    parts.update({
        "render": at_poses(env._render),
        "culling": at_poses(lambda: env._camera.culled(env.data)),
        "physics": at_poses(lambda: [mujoco.mj_step(env.model, env.data) for _ in range(n_physics)]),
        "rewards": at_poses(lambda: [env._collect() for _ in range(env.config.action_repeat)]),
    })
    parts["torchrl_step_overhead"] = parts["total"] - parts["env_step_body"]
    parts["observation_assembly"] = parts["env_step_body"] - sum(parts[k] for k in ("render", "physics", "rewards"))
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


def _depth_image_cost(plain: list[float], with_depth: list[float]) -> dict:
    """Rates with and without the depth image (runs taking turns) and the extra ms per agent step."""
    a, b = statistics.median(plain), statistics.median(with_depth)
    return {"agent_steps_per_s": round(b, 1), "runs": [round(r, 1) for r in with_depth],
            "ratio_to_plain": round(b / a, 3), "extra_ms_per_agent_step": round(1e3 / b - 1e3 / a, 4)}


def run(mazes: tuple[str, ...] = ("static_small", "static_large"), *, steps: int = 2000, repeats: int = 5,
        width: int = 84, height: int = 84) -> dict:
    """The env benchmark: per-maze single-process median, two-process scaling, breakdown.

    Repeats go round the mazes (one run of each, then the next round), so that the
    mazes' medians see the same spells of a shared machine's speed.
    """
    single: dict[str, list[float]] = {maze: [] for maze in mazes}
    double: dict[str, list[float]] = {maze: [] for maze in mazes}
    with_depth: dict[str, list[float]] = {maze: [] for maze in mazes}
    for r in range(repeats):
        for maze in mazes:
            single[maze].append(steps_per_second(maze, steps, seed=r, width=width, height=height))
            with_depth[maze].append(steps_per_second(maze, steps, seed=r, width=width, height=height,
                                                     depth_image=True))
    for _ in range(max(1, math.ceil(repeats / 2))):
        for maze in mazes:
            double[maze].append(parallel_steps_per_second(maze, steps, 2, width=width, height=height))
    result: dict = {"width": width, "height": height, "steps": steps, "repeats": repeats, "mazes": {}}
    for maze in mazes:
        result["mazes"][maze] = {
            "agent_steps_per_s": round(statistics.median(single[maze]), 1),
            "runs": [round(r, 1) for r in single[maze]],
            "two_process_agent_steps_per_s": round(statistics.median(double[maze]), 1),
            "two_process_runs": [round(r, 1) for r in double[maze]],
            "two_process_scaling": round(statistics.median(double[maze]) / statistics.median(single[maze]), 3),
            "ms_per_agent_step": breakdown(maze, min(steps, 1000), width=width, height=height),
            "depth_image": _depth_image_cost(single[maze], with_depth[maze]),
        }
    return result
