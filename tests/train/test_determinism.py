"""Same seed, one worker: the same run bit for bit; the env's rollouts the same in any process."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from navrl.train import TrainConfig, load_checkpoint, train
from navrl.train.checkpoint import checkpoint_path

MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}


def _config(trainer: str, seed: int = 0) -> TrainConfig:
    return TrainConfig(trainer=trainer, maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=400, chunk_len=20,
                       lr=1e-3, rmsprop_eps=1e-5, num_workers=1, envs_per_worker=2, curve_window=50,
                       checkpoint_every=10_000, progress=False, logger="", seed=seed)


def _same_run(runs: list[Path], lines: int) -> None:
    """Runs 0 and 1 (seed 0) wrote the same curve of ``lines`` lines and the same parameters; run 2 (seed 1) others."""
    curves = [(run / "curve.csv").read_text() for run in runs]
    models = [load_checkpoint(checkpoint_path(run))["model"] for run in runs]
    assert curves[0] == curves[1] and len(curves[0].splitlines()) == lines
    assert all(torch.equal(models[0][k], models[1][k]) for k in models[0])
    assert not all(torch.equal(models[0][k], models[2][k]) for k in models[0])


def test_two_batched_runs_with_one_seed_are_identical(tmp_path, small_run, small_config) -> None:
    # The first run is the session's small run (tests/train/conftest.py: 200 agent steps,
    # 5 updates, windows of 100), trained earlier in this process; the same settings again,
    # and with seed 1.
    runs = [small_run, tmp_path / "b", tmp_path / "other-seed"]
    train(small_config(200, logger="csv"), runs[1])
    train(small_config(200, seed=1, logger="csv"), runs[2])
    _same_run(runs, 1 + 200 // 100)


@pytest.mark.slow  # the batched trainer's is by default: test_two_batched_runs_with_one_seed_are_identical
@pytest.mark.parametrize("trainer", ["batched", "a3c"])
def test_two_runs_with_one_seed_are_identical(tmp_path, trainer: str) -> None:
    runs = [tmp_path / "a", tmp_path / "b", tmp_path / "other-seed"]
    for run, seed in zip(runs, (0, 0, 1)):
        train(_config(trainer, seed), run)
    _same_run(runs, 1 + 400 // 50)


_ROLLOUT = """
import hashlib, torch, navrl
from navrl import keys
env = navrl.make_env("tiny", seed=5, width=32, height=32)
td = env.reset()
h = hashlib.sha256()
for a in torch.randint(0, 8, (40,), generator=torch.Generator().manual_seed(1)).tolist():
    td.set(keys.ACTION, torch.tensor(a))
    out, td = env.step_and_maybe_reset(td)
    h.update(out["next", keys.PIXELS].numpy().tobytes()); h.update(out["next", "reward"].numpy().tobytes())
print(h.hexdigest())
"""


def test_a_rollout_is_the_same_in_another_process() -> None:
    there = subprocess.run([sys.executable, "-c", _ROLLOUT], capture_output=True, text=True, timeout=120)
    assert there.returncode == 0, there.stderr
    here = io.StringIO()
    with contextlib.redirect_stdout(here):
        exec(_ROLLOUT, {})
    assert there.stdout.strip() == here.getvalue().strip() and len(here.getvalue().strip()) == 64
