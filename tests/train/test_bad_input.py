"""Bad input fails before any compute with an error that names the problem and the fix."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import torch

import navrl
from navrl.models import make_agent
from navrl.train import CheckpointError, TrainConfig, load_checkpoint, train
from navrl.train.checkpoint import checkpoint_path

MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}


def _config(**kw) -> TrainConfig:
    values = {"trainer": "batched", "maze": MAZE, "agent": {"name": "nav_a3c_d2"}, "total_steps": 40,
              "chunk_len": 20, "num_workers": 1, "envs_per_worker": 2, "curve_window": 100, "progress": False,
              "logger": "", "optimizer": "rmsprop", **kw}
    return TrainConfig(**values)


@pytest.mark.parametrize("change, message", [
    ({"lr": -1e-3}, r"trainer.lr must be a finite positive number, got -0.001"),
    ({"lr": float("nan")}, r"trainer.lr must be a finite positive number"),
    ({"chunk_len": 0}, r"trainer.chunk_len must be a finite positive number, got 0"),
    ({"total_steps": "1e5"}, r"trainer.total_steps must be an integer, got '1e5' \(str\)"),
    ({"num_workers": 0}, r"trainer.num_workers must be at least 1 \(or null for the CPU count\)"),
    ({"rmsprop_alpha": 1.0}, r"trainer.rmsprop_alpha must lie in \[0, 1\)"),
    ({"collector": "fast"}, r"trainer.collector must be one of 'sync', 'async'"),
    ({"aux_update": "both"}, r"trainer.aux_update must be one of 'joint', 'separate'"),
    ({"aux_update": "separate", "trainer": "a3c"}, r"trainer.aux_update=separate is for trainer=batched"),
    ({"trainer": "ppo"}, r"trainer.name must be one of 'batched', 'a3c'"),
    ({"logger": "paper"}, r"logger.kind must be one of '', 'csv', 'tensorboard', 'wandb', 'mlflow'"),
    ({"device": "tpu"}, r"trainer.device"),
    ({"agent": {"name": "nav_a3c_d9"}}, r"unknown agent 'nav_a3c_d9'; valid names are ff_a3c, .*nav_a3c_d2"),
    ({"agent": {"name": "nav_a3c_d2", "options": {"lstm1_size": "big"}}},
     r"agent.options.lstm1_size must be an integer, got 'big'"),
    ({"agent": {"name": "nav_a3c", "options": {"reward_scale": -0.5}}},
     r"reward_scale must be a positive number \(the paper's 0.3 or 0.5\) or None, got -0.5"),
    ({"maze": {"name": "nowhere"}}, r"unknown maze 'nowhere': use one of static_small, .* or the path of a layout"),
    ({"maze": {"name": "tiny", "options": {"depth_shape": [4, 0]}}},
     r"maze.options: depth_shape must be two positive integers"),
    ({"maze": {"name": "tiny", "options": {"colour": "red"}}}, r"unknown maze.options \['colour'\]; valid: .*width"),
    ({"loss": {"gamma": 1.5}}, r"loss.gamma must lie in \[0, 1\], got 1.5"),
    ({"loss": {"beta_d9": 1.0}}, r"unknown loss option\(s\) \['beta_d9'\]; valid: .*beta_d2"),
])
def test_bad_config_values_name_the_key(change: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        _config(**change)


def test_the_hydra_tree_reports_unknown_trainer_keys() -> None:
    from navrl.train import from_conf

    conf = {"maze": MAZE, "agent": {"name": "nav_a3c_d2", "options": {}}, "trainer": {"name": "batched", "lr_": 1},
            "logger": {"kind": "", "options": {}}, "loss": {}, "seed": 0, "curve_window": 100, "progress": False}
    with pytest.raises(ValueError, match=r"unknown training option\(s\) \['lr_'\]"):
        from_conf(conf)


@pytest.fixture(scope="module")
def trained(small_run, tmp_path_factory):
    """A copy of the session's small run (tests/train/conftest.py): a 200-step checkpoint of Nav A3C+D2 at 32 px.

    Its settings are ``_config()``'s wherever a resume compares them (maze, agent, trainer,
    optimizer, curve window).
    """
    return Path(shutil.copytree(small_run, tmp_path_factory.mktemp("trained") / "run"))


def test_resuming_with_another_agent_is_refused_and_the_run_is_kept(trained, tmp_path) -> None:
    before = checkpoint_path(trained).read_bytes()
    with pytest.raises(CheckpointError, match=r"written for agent 'nav_a3c_d2'.*not 'ff_a3c'.*use another run directory"):
        train(_config(agent={"name": "ff_a3c"}, total_steps=80), trained)
    with pytest.raises(CheckpointError, match=r"heads.depth_d2.* has shape .* the env differs"):
        train(_config(maze={"name": "tiny", "options": {**MAZE["options"], "depth_shape": [4, 8]}},
                      total_steps=80), trained)
    with pytest.raises(CheckpointError, match=r"belongs to another run \(optimizer: 'rmsprop' in the run, 'adam'"):
        train(_config(optimizer="adam", total_steps=80), trained)
    assert checkpoint_path(trained).read_bytes() == before


def test_a_finished_run_without_its_checkpoint_is_refused_and_kept(trained, tmp_path) -> None:
    run = Path(shutil.copytree(trained, tmp_path / "clone"))  # as a clone of committed results has it
    (run / "summary.json").write_text('{"auc": 1.0, "agent_steps": 200}\n')
    checkpoint_path(run).unlink()
    kept = {name: (run / name).read_bytes() for name in ("curve.csv", "summary.json", "train_config.json")}
    with pytest.raises(CheckpointError, match=r"finished run \(summary.json\) but no checkpoint .* new run directory"):
        train(_config(total_steps=400), run)
    assert {name: (run / name).read_bytes() for name in kept} == kept


def test_loading_into_another_agent_or_env_names_the_difference(trained) -> None:
    path = checkpoint_path(trained)
    env = navrl.make_env("tiny", seed=0, **MAZE["options"])
    with pytest.raises(CheckpointError, match="written for agent 'nav_a3c_d2'.*not 'nav_a3c'"):
        load_checkpoint(path, agent=make_agent("nav_a3c", env))
    other = navrl.make_env("tiny", seed=0, **{**MAZE["options"], "depth_shape": (4, 8)})
    with pytest.raises(CheckpointError, match=r"parameter heads.depth_d2.* has shape .* the env differs"):
        load_checkpoint(path, agent=make_agent("nav_a3c_d2", other))
    assert load_checkpoint(path, agent=make_agent("nav_a3c_d2", env))["counters"]["agent_steps"] == 200


def test_a_file_that_is_no_checkpoint_is_named(tmp_path) -> None:
    path = tmp_path / "notes.pt"
    torch.save({"weights": torch.zeros(2)}, path)
    with pytest.raises(CheckpointError, match="notes.pt"):
        load_checkpoint(path)
    (tmp_path / "empty.pt").write_bytes(b"")
    with pytest.raises(CheckpointError, match="empty.pt"):
        load_checkpoint(tmp_path / "empty.pt")
