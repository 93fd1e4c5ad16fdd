"""``navrl-train``: the Hydra app that trains one agent on one maze (SPEC sections 5 and 8).

    navrl-train maze=tiny agent=nav_a3c_d2 trainer=batched trainer.total_steps=100000
    navrl-train hydra.run.dir=runs/mine        # again: resumes from runs/mine/checkpoints/last.pt
    navrl-train -m sweep=random64 maze=tiny agent=nav_a3c_d2 launcher=joblib   # docs/sweeps.md

The config tree ships inside the package (``navrl/conf``). The task function
returns the run's AUC so that a sweeper can maximise it. A single run raises on
error (traceback, non-zero exit); inside a sweep (``-m``) each job goes through
:func:`navrl.sweep.run_trial`, which skips finished trials and records a crash in
the trial's ``failed.json`` so that the sweep goes on.
"""

from __future__ import annotations

import logging
import math

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from navrl.sweep import register_resolvers, run_trial
from navrl.train import from_conf, train

logger = logging.getLogger(__name__)


@hydra.main(version_base="1.3", config_path="pkg://navrl.conf", config_name="config")
def _app(conf: DictConfig) -> float:
    """Trains and returns the AUC (a single run: nan when no episode finished)."""
    register_resolvers()  # launcher processes of a sweep import this module afresh
    hydra_conf = HydraConfig.get()
    run_dir = hydra_conf.runtime.output_dir
    values = OmegaConf.to_container(conf, resolve=True)
    if hydra_conf.mode == RunMode.MULTIRUN:
        return run_trial(values, run_dir, overrides=list(hydra_conf.overrides.task))
    summary = train(from_conf(values), run_dir)
    auc = summary["auc"]
    return math.nan if auc is None else float(auc)


def main() -> None:
    """The ``navrl-train`` console script."""
    register_resolvers()  # conf/launcher/ sizes parallel trials with navrl.* resolvers
    _app()


if __name__ == "__main__":
    main()
