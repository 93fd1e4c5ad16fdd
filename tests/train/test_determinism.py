"""Same seed, one worker: the same run bit for bit; the env's rollouts the same in any process."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys

import pytest
import torch

from navrl.train import TrainConfig, load_checkpoint, train
from navrl.train.checkpoint import checkpoint_path

MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}


def _config(trainer: str, seed: int = 0) -> TrainConfig:
    return TrainConfig(trainer=trainer, maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=400, chunk_len=20,
                       lr=1e-3, rmsprop_eps=1e-5, num_workers=1, envs_per_worker=2, curve_window=50,
                       checkpoint_every=10_000, progress=False, logger="", seed=seed)


@pytest.mark.parametrize("trainer", ["batched", pytest.param("a3c", marks=pytest.mark.slow)])
def test_two_runs_with_one_seed_are_identical(tmp_path, trainer: str) -> None:
    runs = [tmp_path / "a", tmp_path / "b", tmp_path / "other-seed"]
    for run, seed in zip(runs, (0, 0, 1)):
        train(_config(trainer, seed), run)
    curves = [(run / "curve.csv").read_text() for run in runs]
    models = [load_checkpoint(checkpoint_path(run))["model"] for run in runs]
    assert curves[0] == curves[1] and len(curves[0].splitlines()) == 1 + 400 // 50
    assert all(torch.equal(models[0][k], models[1][k]) for k in models[0])
    assert not all(torch.equal(models[0][k], models[2][k]) for k in models[0])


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
