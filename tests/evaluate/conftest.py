"""Hand-made episodes with known answers, and a tiny checkpointed run for the end-to-end tests."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pytest
import torch
from torchrl.envs import TransformedEnv

import navrl
from navrl.envs.labels import depth_classes
from navrl.envs.layout import Layout
from navrl.envs.registry import resolve_layout
from navrl.evaluate.episodes import Episode
from navrl.objectives import CompositeLoss, make_loss
from navrl.train import TrainConfig
from navrl.train.checkpoint import checkpoint_path, save_checkpoint

REPEAT = 4  # env steps per agent step


def corridor_walk(layout: Layout, squares: Sequence[tuple[int, int]], steps_per_square: int = 3) -> np.ndarray:
    """World positions that walk through ``squares`` (their centres), ``steps_per_square`` steps each."""
    pts = [layout.to_world(*sq) for sq in squares]
    out = []
    for a, b in zip(pts[:-1], pts[1:]):
        for k in range(steps_per_square):
            f = k / steps_per_square
            out.append(((1 - f) * a[0] + f * b[0], (1 - f) * a[1] + f * b[1]))
    out.append(pts[-1])
    return np.array(out, dtype=np.float32)


def make_episode(layout: Layout, positions: np.ndarray, *, goal_steps: Sequence[int] = (), seed: int = 0,
                 goal_square: tuple[int, int] | None = None, hidden: np.ndarray | None = None,
                 loop_closure: np.ndarray | None = None, loop_prob: np.ndarray | None = None,
                 depth_heads: Sequence[str] = ("depth_d2",), env_clock: np.ndarray | None = None,
                 rng: np.random.Generator | None = None) -> Episode:
    """An :class:`Episode` as ``record_episode`` returns it, from a path and the steps that reach the goal.

    Each agent step lasts :data:`REPEAT` env steps unless ``env_clock`` says otherwise; a
    goal at step ``t`` gives reward 10 on that transition and a respawn at ``t + 1``.
    """
    rng = rng if rng is not None else np.random.default_rng(seed)
    positions = np.asarray(positions, dtype=np.float32)
    n = len(positions)
    goal = np.zeros(n, dtype=bool)
    goal[list(goal_steps)] = True
    respawned = np.zeros(n, dtype=bool)
    respawned[0] = True
    respawned[[t + 1 for t in goal_steps if t + 1 < n]] = True
    squares = [layout.to_square(x, y) for x, y in positions]
    goal_square = goal_square if goal_square is not None else (layout.goals or layout.goal_candidates)[0]
    depth = rng.random((n, 4, 16)).astype(np.float32)
    probs = rng.random((n, 4, 16, 8))
    return Episode(
        seed=seed,
        positions=positions,
        headings=np.zeros(n, dtype=np.float32),
        cells=np.array([layout.cell_index(*sq) for sq in squares]),
        position_classes=np.array([layout.position_class(x, y) for x, y in positions]),
        goal_cell=layout.cell_index(*goal_square),
        actions=rng.integers(0, 8, n),
        rewards=np.where(goal, 10.0, 0.0).astype(np.float32),
        goal=goal,
        fruit=np.zeros(n, dtype=bool),
        respawned=respawned,
        env_clock=env_clock if env_clock is not None else REPEAT * np.arange(1, n + 1),
        loop_closure=loop_closure if loop_closure is not None else np.zeros(n, dtype=np.int64),
        depth=depth,
        depth_class=depth_classes(depth),
        value=np.linspace(0.0, 5.0, n).astype(np.float32),
        policy=np.full((n, 8), 1 / 8, dtype=np.float32),
        hidden=hidden if hidden is not None else rng.normal(size=(n, 16)).astype(np.float32),
        cell_state=rng.normal(size=(n, 16)).astype(np.float32),
        depth_pred={h: probs / probs.sum(-1, keepdims=True) for h in depth_heads},
        loop_prob=loop_prob if loop_prob is not None else rng.random(n),
    )


@pytest.fixture
def tiny_layout() -> Layout:
    return resolve_layout("tiny")[0]


@pytest.fixture
def i_maze_layout() -> Layout:
    return resolve_layout("i_maze")[0]


@pytest.fixture
def episode_factory() -> Callable[..., Episode]:
    """``episode_factory(layout, positions, goal_steps=..., ...)``: see :func:`make_episode`."""
    return make_episode


@pytest.fixture
def tiny_walks(tiny_layout: Layout) -> list[np.ndarray]:
    """Four paths on the tiny maze: down each arm's length to the junction and back out."""
    arms = [[(r, 5) for r in range(1, 5)], [(r, 5) for r in range(9, 5, -1)],
            [(5, c) for c in range(1, 5)], [(5, c) for c in range(9, 5, -1)]]
    return [corridor_walk(tiny_layout, arm + [(5, 5)] + arm[::-1]) for arm in arms]


TINY_MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 160}}


@pytest.fixture(autouse=True)
def _one_torch_thread():
    """One intra-op thread: at these batch sizes more only contend for the 2 shared cores (20x slower)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def write_trained_run(run: Path, agent_name: str = "nav_a3c_d1d2l", updates: int = 3) -> Path:
    """A run directory as ``navrl-train`` leaves it, for ``agent_name`` on tiny at 32 px.

    The agent takes ``updates`` Adam steps of its composed loss on two 20-step chunks
    of the real env (what the batched trainer does, minus the worker processes), then
    ``train_config.json`` and ``checkpoints/last.pt`` are written with navrl's own code.
    """
    cfg = TrainConfig.from_dict({"maze": TINY_MAZE, "agent": {"name": agent_name, "options": {}},
                                 "total_steps": 40 * updates, "chunk_len": 20, "progress": False, "logger": ""})
    torch.manual_seed(0)
    env = navrl.make_env("tiny", seed=0, **cfg.env_kwargs())
    agent = navrl.make_agent(agent_name, env)
    env = TransformedEnv(env, agent.make_transform())
    loss = make_loss(agent)
    optimizer = torch.optim.Adam(agent.parameters(), lr=3e-4)
    for _ in range(updates):
        with torch.no_grad():
            data = torch.stack([env.rollout(20, agent.policy, break_when_any_done=False) for _ in range(2)])
        optimizer.zero_grad()
        CompositeLoss.total(loss(data)).backward()
        optimizer.step()
    env.close()
    run.mkdir(parents=True, exist_ok=True)
    (run / "train_config.json").write_text(json.dumps(cfg.to_dict(), indent=2))
    save_checkpoint(checkpoint_path(run), agent=agent, optimizer=optimizer,
                    counters={"agent_steps": 40 * updates, "updates": updates}, curve={})
    return run


@pytest.fixture
def make_trained_run() -> Callable[..., Path]:
    """:func:`write_trained_run` itself, for a test that needs another agent's run."""
    return write_trained_run


@pytest.fixture(scope="session")
def trained_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """:func:`write_trained_run` of ``nav_a3c_d1d2l`` (every per-step head), once per session.

    Read-only for the tests: copy it (``shutil.copytree``) before writing into it.
    """
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # session scope: the autouse fixture has not run yet
    try:
        return write_trained_run(tmp_path_factory.mktemp("trained") / "run")
    finally:
        torch.set_num_threads(threads)
