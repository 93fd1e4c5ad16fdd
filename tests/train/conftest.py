"""A small batched run, trained once per session, for the tests that start from a finished run.

Every ``train()`` with collector workers spawns processes that import torch and build
their envs (about 8 s on 2 busy cores before the first step): the tests that only
need *a* finished run to break or resume copy this one instead of training their own.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from navrl.train import TrainConfig, train

MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}

#: Agent steps of the session's small run: 5 updates of 40 (one worker, two envs, chunks of 20), 2 curve windows.
SMALL_RUN_STEPS = 200


def _small_config(total_steps: int, *, seed: int = 0, **kw) -> TrainConfig:
    kw = {"num_workers": 1, "envs_per_worker": 2, "checkpoint_every": 10_000, "logger": "", **kw}
    return TrainConfig(trainer="batched", maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=total_steps,
                       chunk_len=20, lr=1e-3, rmsprop_eps=1e-5, curve_window=100, log_every=1, progress=False,
                       seed=seed, **kw)


@pytest.fixture(scope="session")
def small_config() -> Callable[..., TrainConfig]:
    """Factory: ``small_config(total_steps, seed=0, **overrides)``, the small run's settings with another budget.

    Nav A3C+D2 on tiny at 32 px, the batched trainer with RMSProp, one collector worker
    of two envs, chunks of 20 (40 agent steps an update), windows of 100, a log line
    every update, no logger unless asked.
    """
    return _small_config


@pytest.fixture(scope="session")
def small_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished run of ``small_config(SMALL_RUN_STEPS, logger="csv")``: checkpoint, curve, summary, csv logs.

    Read-only for the tests: copy it (``shutil.copytree``) before writing into it.
    """
    run = tmp_path_factory.mktemp("small_run") / "run"
    train(_small_config(SMALL_RUN_STEPS, logger="csv"), run)
    return run
