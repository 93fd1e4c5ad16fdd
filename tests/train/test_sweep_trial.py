"""``run_trial``: continuation (finished trials are not trained again), failures in failed.json, and sizing."""

from __future__ import annotations

import json

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import OmegaConf

from navrl.sweep import TrialMismatchError, parallel_trials, run_trial, trial_cpus
from navrl.train import TrainConfig


@pytest.fixture(scope="module")
def values() -> dict:
    """The resolved config tree of one tiny trial."""
    GlobalHydra.instance().clear()
    with initialize_config_module(config_module="navrl.conf", version_base="1.3"):
        conf = compose(config_name="config", overrides=["sweep=random64", "agent=ff_a3c", "trainer.total_steps=100",
                                                        "trainer.num_workers=1", "logger=none"])
    GlobalHydra.instance().clear()
    return OmegaConf.to_container(conf, resolve=True)


class FakeTrainer:
    """Stands in for ``navrl.train.train``: writes what a run writes, with a chosen AUC, and counts calls."""

    def __init__(self, auc: float | None = 3.5, error: Exception | None = None) -> None:
        self.auc, self.error, self.calls = auc, error, 0

    def __call__(self, cfg: TrainConfig, run_dir) -> dict:
        self.calls += 1
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "train_config.json").write_text(json.dumps(cfg.to_dict(), default=str))
        if self.error is not None:
            raise self.error
        summary = {"auc": self.auc, "final_score": self.auc, "agent_steps": cfg.total_steps}
        (run_dir / "summary.json").write_text(json.dumps(summary))
        return summary


def test_trial_trains_once_and_is_skipped_when_finished(tmp_path, values) -> None:
    fake = FakeTrainer(auc=3.5)
    assert run_trial(values, tmp_path / "0", train_fn=fake) == 3.5
    assert run_trial(values, tmp_path / "0", train_fn=fake) == 3.5
    assert fake.calls == 1


def test_larger_budget_trains_a_finished_trial_further(tmp_path, values) -> None:
    fake = FakeTrainer(auc=1.0)
    run_trial(values, tmp_path / "0", train_fn=fake)
    longer = {**values, "trainer": {**values["trainer"], "total_steps": 200}}
    fake.auc = 2.0
    assert run_trial(longer, tmp_path / "0", train_fn=fake) == 2.0 and fake.calls == 2


def test_other_configuration_in_the_trial_dir_is_refused(tmp_path, values) -> None:
    run_trial(values, tmp_path / "0", train_fn=FakeTrainer())
    other = {**values, "trainer": {**values["trainer"], "lr": 4e-4}}
    fake = FakeTrainer()
    with pytest.raises(TrialMismatchError, match=r"other values of \['lr'\].*fresh hydra.sweep.dir"):
        run_trial(other, tmp_path / "0", train_fn=fake)
    assert fake.calls == 0 and not (tmp_path / "0" / "failed.json").exists()


def test_crash_is_recorded_and_raised_and_cleared_by_a_successful_rerun(tmp_path, values) -> None:
    with pytest.raises(ValueError, match="diverged"):
        run_trial(values, tmp_path / "0", overrides=["trainer.lr=1e-4"],
                  train_fn=FakeTrainer(error=ValueError("diverged")))
    record = json.loads((tmp_path / "0" / "failed.json").read_text())
    assert record["error"] == "ValueError: diverged" and record["overrides"] == ["trainer.lr=1e-4"]
    assert "Traceback" in record["traceback"] and "diverged" in record["traceback"]
    assert record["agent"]["name"] == "ff_a3c" and record["maze"]["name"] == "tiny"  # reportable without a run
    assert run_trial(values, tmp_path / "0", train_fn=FakeTrainer(auc=5.0)) == 5.0
    assert not (tmp_path / "0" / "failed.json").exists()


def test_run_without_an_episode_is_a_failed_trial(tmp_path, values) -> None:
    with pytest.raises(RuntimeError, match="no episode finished"):
        run_trial(values, tmp_path / "0", train_fn=FakeTrainer(auc=None))
    assert "no episode finished" in json.loads((tmp_path / "0" / "failed.json").read_text())["error"]


def test_invalid_configuration_is_recorded_too(tmp_path, values) -> None:
    bad = {**values, "trainer": {**values["trainer"], "lr": -1.0}}
    with pytest.raises(ValueError, match="trainer.lr"):
        run_trial(bad, tmp_path / "0", train_fn=FakeTrainer())
    assert "trainer.lr" in json.loads((tmp_path / "0" / "failed.json").read_text())["error"]


@pytest.mark.parametrize(("workers", "cores", "trials"), [(1, 16, 16), (4, 16, 4), (16, 16, 1), (None, 16, 1),
                                                          (32, 16, 1), (3, 16, 5)])
def test_parallel_trials_fit_the_cores(workers, cores, trials) -> None:
    assert parallel_trials(workers, cores) == trials


def test_sizing_errors_name_the_key() -> None:
    with pytest.raises(ValueError, match="trainer.num_workers"):
        parallel_trials(0, 4)
    with pytest.raises(ValueError, match="trainer.num_workers=16"):
        trial_cpus(None)
    assert trial_cpus(8) == 8 and parallel_trials(None) == 1
