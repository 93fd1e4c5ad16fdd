"""``navrl-train``: the Hydra app that trains one agent on one maze (SPEC sections 5 and 8).

    navrl-train maze=tiny agent=nav_a3c_d2 trainer=batched trainer.total_steps=100000
    navrl-train hydra.run.dir=runs/mine        # again: resumes from runs/mine/checkpoints/last.pt

The config tree ships inside the package (``navrl/conf``). The task function
returns the run's AUC so that a sweeper can maximise it.
"""

from __future__ import annotations

import logging
import math

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from navrl.train import from_conf, train

logger = logging.getLogger(__name__)


@hydra.main(version_base="1.3", config_path="pkg://navrl.conf", config_name="config")
def main(conf: DictConfig) -> float:
    """Trains and returns the AUC (nan when no episode finished)."""
    cfg = from_conf(OmegaConf.to_container(conf, resolve=True))
    run_dir = HydraConfig.get().runtime.output_dir
    summary = train(cfg, run_dir)
    auc = summary["auc"]
    return math.nan if auc is None else float(auc)


if __name__ == "__main__":
    main()
