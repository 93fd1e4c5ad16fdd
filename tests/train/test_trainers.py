"""Tiny in-process training runs of both trainers: parameters change, files appear, resume continues."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest
import torch

from navrl import keys
from navrl.train import TrainConfig, load_checkpoint, train
from navrl.train.batched import make_collector
from navrl.train.checkpoint import checkpoint_path
from navrl.train.run import build_agent

# 32 px, 30-agent-step episodes, chunks of 20: chunks straddle episode ends.
MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}


def _config(trainer: str, total_steps: int, **kw) -> TrainConfig:
    return TrainConfig(trainer=trainer, maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=total_steps,
                       chunk_len=20, lr=1e-3, rmsprop_eps=1e-5, num_workers=kw.pop("num_workers", 2),
                       envs_per_worker=2, curve_window=100, checkpoint_every=10_000, log_every=kw.pop("log_every", 2),
                       progress=False, **kw)


def _rows(path) -> list[dict[str, str]]:
    return list(csv.DictReader(path.open()))


def test_a_batched_run_changes_every_parameter_and_writes_its_files(small_run, small_config) -> None:
    """What test_train_then_resume checks of a first run, on the session's small run (tests/train/conftest.py)."""
    torch.manual_seed(0)
    initial = build_agent(small_config(1))[0].state_dict()  # the trainer's, from the same seed
    summary = json.loads((small_run / "summary.json").read_text())
    assert {"auc", "final_score", "agent_steps", "wall_s"} <= set(summary)
    assert (summary["agent_steps"], summary["updates"]) == (200, 5) and summary["episodes"] > 0
    saved = load_checkpoint(checkpoint_path(small_run))
    assert saved["counters"]["agent_steps"] == 200
    changed = [k for k, v in saved["model"].items() if not torch.equal(v, initial[k])]
    assert len(changed) == len(initial), f"unchanged: {sorted(set(initial) - set(changed))}"
    rows = _rows(small_run / "curve.csv")
    assert [int(r["agent_steps"]) for r in rows] == [100, 200]
    assert sum(int(r["episodes"]) for r in rows) == summary["episodes"]
    assert (small_run / "logs" / "train" / "scalars" / "loss_objective.csv").exists()


# The batched variants are by default elsewhere: a first run's parameters and files in
# test_a_batched_run_changes_every_parameter_and_writes_its_files; a resume that trains on, one curve
# continued, in test_a_resume_with_a_larger_budget_restarts_the_linear_schedule_on_it (RMSProp) and
# tests/train/test_cli.py::test_navrl_train_runs_and_resumes (Adam); Adam's states saved and loaded
# in test_separate_auxiliary_updates_keep_two_optimisers_and_resume.
@pytest.mark.parametrize("trainer, optimizer", [pytest.param("batched", "rmsprop", marks=pytest.mark.slow),
                                                ("a3c", "rmsprop"),
                                                pytest.param("batched", "adam", marks=pytest.mark.slow)])
def test_train_then_resume(tmp_path, trainer: str, optimizer: str) -> None:
    torch.manual_seed(0)
    initial = build_agent(_config(trainer, 1))[0].state_dict()
    summary = train(_config(trainer, 200, optimizer=optimizer), tmp_path)
    assert summary["agent_steps"] >= 200 and summary["updates"] > 0 and summary["episodes"] > 0
    saved = load_checkpoint(checkpoint_path(tmp_path))
    assert saved["counters"]["agent_steps"] == summary["agent_steps"]
    changed = [k for k, v in saved["model"].items() if not torch.equal(v, initial[k])]
    assert len(changed) == len(initial), f"unchanged: {sorted(set(initial) - set(changed))}"
    rows = _rows(tmp_path / "curve.csv")
    assert [int(r["agent_steps"]) for r in rows[:2]] == [100, 200]
    assert sum(int(r["episodes"]) for r in rows) == summary["episodes"]
    on_disk = json.loads((tmp_path / "summary.json").read_text())
    assert {"auc", "final_score", "agent_steps", "wall_s"} <= set(on_disk)
    assert (tmp_path / "logs" / "train" / "scalars" / "loss_objective.csv").exists()

    first = summary["agent_steps"]
    resumed = train(_config(trainer, 400, optimizer=optimizer), tmp_path)
    assert resumed["agent_steps"] >= 400 and resumed["updates"] > summary["updates"]
    again = load_checkpoint(checkpoint_path(tmp_path))
    assert again["counters"]["agent_steps"] == resumed["agent_steps"] > first
    rows = _rows(tmp_path / "curve.csv")
    ends = [int(r["agent_steps"]) for r in rows]
    assert ends == sorted(ends) and ends[:4] == [100, 200, 300, 400]  # one curve, continued


def test_collector_chunks_carry_recurrent_state() -> None:
    cfg = _config("batched", 100, num_workers=1)
    agent = build_agent(cfg)[0]
    collector = make_collector(cfg, agent)
    try:
        it = iter(collector)
        a = next(it).reshape(-1, cfg.chunk_len)
        b = next(it).reshape(-1, cfg.chunk_len)
    finally:
        collector.shutdown()
    assert a.shape == b.shape == torch.Size([2, 20])
    for key in ("recurrent_state_h1", "recurrent_state_c2"):
        # The state b starts in is the state a ended in (no reset at the boundary: 20 < 30 steps).
        assert not a["next", "done"][:, -1].any()
        assert torch.equal(b[key][:, 0], a["next", key][:, -1])
        assert b[key][:, 0].abs().sum() > 0
    # b holds an episode end (step 30 of 40): the next step restarts with is_init and a zero state.
    t = int(b["next", "done"][0].squeeze(-1).nonzero()[0])
    assert b["is_init"][0, t + 1].all() and not b["is_init"][0, t].any()
    assert b["recurrent_state_h2"][0, t + 1].abs().sum() == 0


def test_learner_device_choice_and_parameter_copy() -> None:
    from navrl.train.batched import copy_parameters, learner_device

    assert learner_device("cpu") == torch.device("cpu")
    assert learner_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    if not torch.cuda.is_available():
        with pytest.raises(RuntimeError, match="trainer.device=cpu"):
            learner_device("cuda")
    with pytest.raises(ValueError, match="not a torch device"):
        TrainConfig(device="gpu0")
    with pytest.raises(ValueError, match="a3c's Hogwild"):
        TrainConfig(trainer="a3c", device="cuda")
    # The learner -> workers copy: every parameter and buffer, in place.
    agent, _ = build_agent(_config("batched", 100))
    other, _ = build_agent(_config("batched", 100))
    before = [p.data_ptr() for p in other.parameters()]
    copy_parameters(agent, other)
    assert [p.data_ptr() for p in other.parameters()] == before
    for a, b in zip(agent.state_dict().values(), other.state_dict().values()):
        assert torch.equal(a, b)


def test_a_logger_without_its_package_fails_with_the_fix(tmp_path, monkeypatch) -> None:
    import navrl.train.run as run_module

    def missing(*args, **kwargs):
        raise ImportError("torch.utils.tensorboard could not be imported")

    monkeypatch.setattr(run_module, "get_logger", missing)
    cfg = _config("batched", 100, logger="tensorboard")
    agent, repeat = build_agent(cfg)
    optimizer = torch.optim.Adam(agent.parameters())
    with pytest.raises(RuntimeError, match=r"pip install 'navrl\[tensorboard\]', or use logger=csv"):
        run_module.Run(tmp_path, cfg, agent, optimizer, action_repeat=repeat, trainer="batched")


def test_tensorboard_logger_writes_events(tmp_path) -> None:
    pytest.importorskip("tensorboard", reason="the navrl[tensorboard] extra is not installed")
    cfg = _config("batched", 80, logger="tensorboard")
    train(cfg, tmp_path)
    assert list((tmp_path / "logs").rglob("events.out.tfevents.*"))


def test_a_resume_with_a_larger_budget_restarts_the_linear_schedule_on_it(tmp_path, small_run, small_config) -> None:
    # The session's small run (tests/train/conftest.py): 200 agent steps of 40 per update, lr 1e-3
    # annealed, a log line every update; resumed with a budget of 400. The lr of an update that
    # starts at agent step s is lr * (1 - s / total_steps), with the total of the call running it:
    # after the resume, the new one (docs/training.md, "Resume").
    run = Path(shutil.copytree(small_run, tmp_path / "run"))
    resumed = train(small_config(400, logger="csv"), run)
    assert (resumed["agent_steps"], resumed["updates"]) == (400, 10)
    assert load_checkpoint(checkpoint_path(run))["counters"]["agent_steps"] == 400
    assert [int(r["agent_steps"]) for r in _rows(run / "curve.csv")] == [100, 200, 300, 400]  # one curve, continued
    rows = [r for r in csv.reader((run / "logs" / "train" / "scalars" / "lr.csv").open()) if r]
    logged = {int(float(step)): float(lr) for step, lr in rows}
    assert sorted(logged) == list(range(40, 440, 40))  # logged after each update, at its end
    before = {40: 1e-3, 80: 8e-4, 120: 6e-4, 160: 4e-4, 200: 2e-4}  # s = 0, 40, ..., 160 of 200
    after = {240: 5e-4, 280: 4e-4, 320: 3e-4, 360: 2e-4, 400: 1e-4}  # s = 200, 240, ..., 360 of 400
    assert logged == pytest.approx({**before, **after})


def test_separate_auxiliary_updates_keep_two_optimisers_and_resume(tmp_path) -> None:
    from navrl.train.optim import SplitOptimizer  # noqa: F401 (the checkpoint holds its two states)

    summary = train(_config("batched", 160, optimizer="adam", aux_update="separate"), tmp_path)
    assert summary["updates"] == 2
    saved = load_checkpoint(checkpoint_path(tmp_path))
    agent = build_agent(_config("batched", 1))[0]
    names = [n for n, p in agent.named_parameters()]
    rl_state, aux_state = saved["optimizer"]["rl"]["state"], saved["optimizer"]["aux"]["state"]
    # The RL step never reaches the depth head; the depth step never the policy or value heads.
    assert not any(names[i].startswith("heads.depth_d2") for i in rl_state)
    assert not any(names[i].startswith(("policy_head", "value_head")) for i in aux_state)
    assert any(names[i].startswith("heads.depth_d2") for i in aux_state)
    assert any(names[i].startswith("encoder") for i in aux_state) and any(names[i].startswith("encoder") for i in rl_state)
    # The same command again: both states load into the two optimisers and are saved back unchanged.
    resumed = train(_config("batched", 160, optimizer="adam", aux_update="separate"), tmp_path)
    assert resumed["updates"] == 2
    again = load_checkpoint(checkpoint_path(tmp_path))["optimizer"]
    for part in ("rl", "aux"):
        states = saved["optimizer"][part]["state"]
        assert again[part]["state"].keys() == states.keys()
        assert all(torch.equal(again[part]["state"][i][k], v) for i, s in states.items() for k, v in s.items())
    with pytest.raises(Exception, match="aux_update"):
        train(_config("batched", 320, optimizer="adam"), tmp_path)  # another update rule: not the same run


def test_async_collection_updates_on_every_workers_rows(tmp_path, monkeypatch) -> None:
    import navrl.train.batched as batched

    shapes, workers = [], []
    update = batched._update

    def recording(run, cfg, data, *args):
        shapes.append(tuple(data.shape))
        workers.append(data.get(keys.WORKER)[:, 0].tolist())
        return update(run, cfg, data, *args)

    monkeypatch.setattr(batched, "_update", recording)
    summary = train(_config("batched", 240, optimizer="adam", collector="async"), tmp_path)
    # 2 workers x 2 envs: each update has 4 rows of 20 steps, from two deliveries.
    assert shapes and set(shapes) == {(4, 20)}
    assert all(w == [0, 0, 1, 1] for w in workers)  # each update: one chunk of each worker
    assert summary["agent_steps"] == 80 * len(shapes) >= 240 and summary["updates"] == len(shapes)
    # One chunk from each worker an update; the steps' policy versions reached the learner.
    assert summary["chunks_learned"] == 2 * len(shapes)
    assert 0 <= summary["policy_lag_mean"] <= summary["policy_lag_max"] <= summary["updates"]
    # An async run's resume: tests/train/test_cli.py::test_navrl_train_runs_and_resumes (trainer=batched is async).
