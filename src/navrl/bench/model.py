"""Model throughput: learner frames/s and batched inference steps/s of every agent.

``run(out_path)`` times, for each agent of :data:`navrl.models.AGENTS` at 84 x 84:

- the learner: forward and backward of the agent's composed loss
  (:func:`navrl.objectives.make_loss`) on a chunk of 16 rows x 50 steps, in frames
  (agent steps) per second, from the median of 5 iterations;
- acting: the policy in step mode on a batch of 16 envs (and of 1), in policy calls
  per second and agent steps (calls x batch) per second, from the median call.

Both on the CPU at 1 thread (an A3C worker per core) and at torch's default thread
count, and on CUDA when it is available. Inputs are synthetic (random pixels, a reset
inside each row): the networks' cost does not depend on them, and only the env's
specs are needed. ``navrl-bench model [--out out.json]``.
"""

from __future__ import annotations

import json
import os
import statistics
import time
from pathlib import Path
from typing import Any

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.envs.utils import step_mdp

import navrl
from navrl import keys
from navrl.envs import MazeEnv
from navrl.models import AGENTS, Agent, make_agent
from navrl.objectives import CompositeLoss, make_loss


def spec_env(width: int = 84, height: int = 84) -> MazeEnv:
    """The maze env whose specs size the agents (it is never stepped: no GL context)."""
    return navrl.make_env("static_small", width=width, height=height)


def _observations(
    batch: int, env: MazeEnv, g: torch.Generator, device: torch.device
) -> TensorDict:
    obs = env.observation_spec
    h, w, _ = obs[keys.PIXELS].shape
    reward = (torch.rand(batch, 1, generator=g) < 0.1).float()
    return TensorDict(
        {
            keys.PIXELS: torch.randint(0, 256, (batch, h, w, 3), generator=g, dtype=torch.uint8),
            keys.VELOCITY: torch.randn(batch, 6, generator=g),
            keys.PREV_ACTION: torch.nn.functional.one_hot(
                torch.randint(0, 8, (batch,), generator=g), 8
            ).float(),
            keys.PREV_REWARD: reward,
            keys.TARGETS: {
                "depth": torch.rand(batch, 4, 16, generator=g),
                "depth_class": torch.randint(0, 8, (batch, 4, 16), generator=g),
                "loop_closure": torch.randint(0, 2, (batch, 1), generator=g),
            },
        },
        batch_size=[batch],
    ).to(device)


def _flags(done: torch.Tensor) -> dict[str, torch.Tensor]:
    """Episode ends by truncation, as in the maze env."""
    return {keys.DONE: done, keys.TERMINATED: torch.zeros_like(done), keys.TRUNCATED: done.clone()}


def _initial_state(agent: Agent, batch: int, device: torch.device) -> TensorDict:
    """Zero recurrent states with the primers' keys and shapes."""
    td = TensorDict({}, batch_size=[batch], device=device)
    for transform in agent.make_transform():
        primers = getattr(transform, "primers", None)
        if primers is not None:
            for key, spec in primers.items(True, True):
                td.set(key, torch.zeros(batch, *spec.shape, device=device))
    return td


def _act(
    agent: Agent,
    env: MazeEnv,
    batch: int,
    steps: int,
    device: torch.device,
    reset_at: int | None,
):
    """Steps the policy ``steps`` times on a batch; returns the chunk and median s per call."""
    g = torch.Generator().manual_seed(0)
    state = _initial_state(agent, batch, device)
    td = _observations(batch, env, g, device).update(state)
    td.update(_flags(torch.zeros(batch, 1, dtype=torch.bool, device=device)))
    td.set(keys.IS_INIT, torch.ones(batch, 1, dtype=torch.bool, device=device))
    chunk = []
    elapsed = []
    with torch.no_grad():
        for t in range(steps):
            start = time.perf_counter()
            agent.policy(td)
            if device.type == "cuda":
                torch.cuda.synchronize()
            elapsed.append(time.perf_counter() - start)
            nxt = _observations(batch, env, g, device)
            done = torch.zeros(batch, 1, dtype=torch.bool, device=device)
            if reset_at is not None and t == reset_at:
                done[: batch // 2] = True
            nxt.update(_flags(done))
            nxt.set(keys.REWARD, nxt.get(keys.PREV_REWARD).clone())
            nxt.set(keys.IS_INIT, torch.zeros_like(done))
            for key in list(td.keys(True, True)):
                if isinstance(key, tuple) and key[0] == "next":
                    nxt.set(key[1:], td.get(key))
            td.set("next", nxt)
            chunk.append(td)
            td = step_mdp(td)
            if done.any():  # the rows that ended start a new episode from zero state
                td.set(keys.IS_INIT, done.clone())
                for key, value in state.items(True, True):
                    td.set(
                        key, torch.where(done.view(-1, *[1] * (value.ndim - 1)), 0.0, td.get(key))
                    )
    # The median call: robust to other processes taking the cores for a moment.
    return torch.stack(chunk, 1), statistics.median(elapsed)


def _time_learner(agent: Agent, data: TensorDictBase, repeats: int, device: torch.device) -> float:
    loss = make_loss(agent).to(device)
    times = []
    for i in range(repeats + 1):  # the first call warms up
        agent.zero_grad(set_to_none=True)
        start = time.perf_counter()
        CompositeLoss.total(loss(data)).backward()
        if device.type == "cuda":
            torch.cuda.synchronize()
        if i:
            times.append(time.perf_counter() - start)
    return statistics.median(times)


def benchmark_device(
    device: torch.device,
    *,
    names: list[str],
    batch: int,
    steps: int,
    width: int,
    height: int,
    repeats: int,
    inference_steps: int,
) -> dict[str, Any]:
    env = spec_env(width, height)
    results: dict[str, Any] = {}
    for name in names:
        torch.manual_seed(0)
        agent = make_agent(name, env).to(device)
        data, _ = _act(agent, env, batch, steps, device, reset_at=steps // 2)
        seconds = _time_learner(agent, data, repeats, device)
        _, per_call = _act(agent, env, batch, inference_steps, device, reset_at=None)
        _, per_call_1 = _act(agent, env, 1, inference_steps, device, reset_at=None)
        results[name] = {
            "params": sum(p.numel() for p in agent.parameters()),
            "train_seconds_per_chunk": round(seconds, 4),
            "train_frames_per_s": round(batch * steps / seconds, 1),
            f"inference_calls_per_s_batch{batch}": round(1 / per_call, 1),
            f"inference_steps_per_s_batch{batch}": round(batch / per_call, 1),
            "inference_ms_batch1": round(1000 * per_call_1, 3),
        }
    return results


def run(
    out_path: str | None = None,
    *,
    names: list[str] | None = None,
    batch: int = 16,
    steps: int = 50,
    width: int = 84,
    height: int = 84,
    repeats: int = 5,
    inference_steps: int = 50,
    threads: tuple[int, ...] | None = None,
) -> dict[str, Any]:
    """Times every agent on the CPU (and CUDA when available); writes JSON to ``out_path`` if given.

    Args:
        out_path: where to write the JSON, or ``None``.
        names: agents to time (all by default).
        batch, steps: the learner's chunk (16 rows x 50 steps) and the acting batch.
        width, height: image size.
        repeats: timed learner iterations after one warm-up (the median is reported).
        inference_steps: policy calls timed per batch size.
        threads: CPU thread counts to time at; by default 1 (one A3C worker per core)
            and torch's default when that is more.
    """
    names = list(AGENTS) if names is None else names
    default_threads = torch.get_num_threads()
    if threads is None:
        threads = tuple(sorted({1, default_threads}))
    settings = dict(
        names=names,
        batch=batch,
        steps=steps,
        width=width,
        height=height,
        repeats=repeats,
        inference_steps=inference_steps,
    )
    result: dict[str, Any] = {
        "benchmark": "model",
        "image": [height, width],
        "chunk": {"batch": batch, "steps": steps},
        "torch": torch.__version__,
        "cpu_count": os.cpu_count(),
        "load_average_before": [round(x, 2) for x in os.getloadavg()],
        "cpu": {},
    }
    try:
        for n in threads:
            torch.set_num_threads(n)
            result["cpu"][f"threads_{n}"] = benchmark_device(torch.device("cpu"), **settings)
    finally:
        torch.set_num_threads(default_threads)
    if torch.cuda.is_available():
        result["cuda_device"] = torch.cuda.get_device_name()
        result["cuda"] = benchmark_device(torch.device("cuda"), **settings)
    result["load_average_after"] = [round(x, 2) for x in os.getloadavg()]
    if out_path is not None:
        path = Path(out_path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(result, indent=2) + "\n")
    return result
