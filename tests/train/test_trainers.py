"""Tiny in-process training runs of both trainers: parameters change, files appear, resume continues."""

from __future__ import annotations

import csv
import json

import pytest
import torch

from navrl.train import TrainConfig, load_checkpoint, train
from navrl.train.batched import make_collector
from navrl.train.checkpoint import checkpoint_path
from navrl.train.run import build_agent

# 32 px, 30-agent-step episodes, chunks of 20: chunks straddle episode ends.
MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}


def _config(trainer: str, total_steps: int, **kw) -> TrainConfig:
    return TrainConfig(trainer=trainer, maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=total_steps,
                       chunk_len=20, lr=1e-3, rmsprop_eps=1e-5, num_workers=kw.pop("num_workers", 2),
                       envs_per_worker=2, curve_window=100, checkpoint_every=10_000, log_every=2,
                       progress=False, **kw)


def _rows(path) -> list[dict[str, str]]:
    return list(csv.DictReader(path.open()))


@pytest.mark.parametrize("trainer, optimizer", [("batched", "rmsprop"), ("a3c", "rmsprop"), ("batched", "adam")])
def test_train_then_resume(tmp_path, trainer: str, optimizer: str) -> None:
    torch.manual_seed(0)
    initial = build_agent(_config(trainer, 1))[0].state_dict()
    summary = train(_config(trainer, 240, optimizer=optimizer), tmp_path)
    assert summary["agent_steps"] >= 240 and summary["updates"] > 0 and summary["episodes"] > 0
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
    resumed = train(_config(trainer, 480, optimizer=optimizer), tmp_path)
    assert resumed["agent_steps"] >= 480 and resumed["updates"] > summary["updates"]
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
