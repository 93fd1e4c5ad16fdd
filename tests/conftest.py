"""Shared fixtures: a small fake maze env with the real env's specs (SPEC section 2).

The fake env has exactly the observation, action, reward and done specs of
``navrl.envs`` (random pixels and targets, episodes ending by truncation), so the
model and loss tests do not need MuJoCo; tests of the real env use
``navrl.make_env``.
"""

from __future__ import annotations

import importlib.util
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

import pytest

if importlib.util.find_spec("torch") is None:  # the stack lives in the venv, not the system Python
    pytest.exit("navrl's tests need its environment: run `. .venv/bin/activate && python -m pytest` "
                "(install it first with `bash scripts/install.sh`)", returncode=4)

import absl.logging
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from navrl import keys

# absl (imported by dm_control) builds its handler on whatever sys.stderr is at import, and
# Hydra's logging setup closes every handler it finds: under pytest's capture that closed
# pytest's own capture file mid-run ("lost sys.stderr"). Bound to the real stderr, absl
# leaves it open (it never closes sys.__stderr__).
absl.logging.get_absl_handler().python_handler.stream = sys.__stderr__


class FakeMazeEnv(EnvBase):
    """Random observations with the maze env's specs; episodes of ``episode_steps`` agent steps.

    Rewards are +1 with probability 0.15 and -1 with probability 0.05, so reward
    prediction has all three classes.
    """

    def __init__(
        self, width: int = 32, height: int = 32, episode_steps: int = 10, seed: int = 0
    ) -> None:
        super().__init__(batch_size=torch.Size([]))
        self.width, self.height, self.episode_steps = width, height, episode_steps
        self._make_spec()
        self.set_seed(seed)

    def _make_spec(self) -> None:
        self.observation_spec = Composite(
            {
                keys.PIXELS: Bounded(0, 255, shape=(self.height, self.width, 3), dtype=torch.uint8),
                keys.VELOCITY: Unbounded(shape=(6,)),
                keys.PREV_ACTION: Bounded(0.0, 1.0, shape=(8,)),
                keys.PREV_REWARD: Unbounded(shape=(1,)),
                keys.DEPTH_IMAGE: Bounded(0.0, 1.0, shape=(self.height, self.width, 1)),  # as with depth_image=True
                keys.TARGETS: Composite(
                    depth=Bounded(0.0, 1.0, shape=(4, 16)),
                    depth_class=Categorical(8, shape=(4, 16), dtype=torch.int64),
                    loop_closure=Categorical(2, shape=(1,), dtype=torch.int64),
                ),
                keys.TRUTH: Composite(
                    position=Unbounded(shape=(2,)),
                    heading=Unbounded(shape=(1,)),
                    cell=Categorical(20, shape=(), dtype=torch.int64),
                ),
                "step_count": Unbounded(shape=(1,), dtype=torch.int64),
            }
        )
        self.action_spec = Categorical(8, shape=(), dtype=torch.int64)
        self.reward_spec = Unbounded(shape=(1,))
        self.done_spec = Composite(
            done=Categorical(2, shape=(1,), dtype=torch.bool),
            terminated=Categorical(2, shape=(1,), dtype=torch.bool),
            truncated=Categorical(2, shape=(1,), dtype=torch.bool),
        )

    def _set_seed(self, seed: int | None) -> None:
        self.rng = torch.Generator().manual_seed(0 if seed is None else seed)

    def _observation(
        self, prev_action: torch.Tensor, prev_reward: torch.Tensor, count: int
    ) -> dict:
        g = self.rng
        return {
            keys.PIXELS: torch.randint(
                0, 256, (self.height, self.width, 3), generator=g, dtype=torch.uint8
            ),
            keys.VELOCITY: torch.randn(6, generator=g),
            keys.PREV_ACTION: prev_action,
            keys.PREV_REWARD: prev_reward,
            keys.DEPTH_IMAGE: torch.rand(self.height, self.width, 1, generator=g),
            keys.TARGETS: {
                "depth": torch.rand(4, 16, generator=g),
                "depth_class": torch.randint(0, 8, (4, 16), generator=g),
                "loop_closure": torch.randint(0, 2, (1,), generator=g),
            },
            keys.TRUTH: {
                "position": torch.rand(2, generator=g) * 5,
                "heading": torch.rand(1, generator=g) * 6.28,
                "cell": torch.randint(0, 20, (), generator=g),
            },
            "step_count": torch.tensor([count]),
        }

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        obs = self._observation(torch.zeros(8), torch.zeros(1), 0)
        flags = {
            k: torch.zeros(1, dtype=torch.bool)
            for k in (keys.DONE, keys.TERMINATED, keys.TRUNCATED)
        }
        return TensorDict({**obs, **flags}, batch_size=[])

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action = tensordict.get(keys.ACTION)
        count = int(tensordict.get("step_count")) + 1
        u = float(torch.rand((), generator=self.rng))
        reward = torch.tensor([1.0 if u < 0.15 else (-1.0 if u > 0.95 else 0.0)])
        obs = self._observation(torch.nn.functional.one_hot(action, 8).float(), reward, count)
        truncated = torch.tensor([count >= self.episode_steps])
        return TensorDict(
            {
                **obs,
                keys.REWARD: reward,
                keys.DONE: truncated.clone(),
                keys.TERMINATED: torch.zeros(1, dtype=torch.bool),
                keys.TRUNCATED: truncated,
            },
            batch_size=[],
        )


@pytest.fixture
def make_fake_env() -> Callable[..., FakeMazeEnv]:
    """Factory: ``make_fake_env(width=32, height=32, episode_steps=10, seed=0)``."""
    return FakeMazeEnv


@pytest.fixture(params=[(32, 32), (48, 40)], ids=["32x32", "48x40"])
def fake_env(request: pytest.FixtureRequest) -> FakeMazeEnv:
    """The fake env at a square and a non-square resolution."""
    width, height = request.param
    return FakeMazeEnv(width=width, height=height)


def benchmark_script(name: str) -> ModuleType:
    """``benchmarks/<name>.py`` imported as a module (the scripts there are not part of the package)."""
    folder = Path(__file__).resolve().parents[1] / "benchmarks"
    if str(folder) not in sys.path:  # as when run as a script: the scripts import each other
        sys.path.insert(0, str(folder))
    path = folder / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def learning_benchmark() -> ModuleType:
    """``benchmarks/learning.py`` as a module."""
    return benchmark_script("learning")


@pytest.fixture(scope="session")
def experiments_script() -> ModuleType:
    """``benchmarks/experiments.py`` (the lab record's index) as a module."""
    return benchmark_script("experiments")


@pytest.fixture(scope="session")
def results_doc_script() -> ModuleType:
    """``benchmarks/results_doc.py`` (docs/results.md and the README's table) as a module."""
    return benchmark_script("results_doc")
