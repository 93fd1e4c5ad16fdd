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
    print(end_of_run(summary, run_dir), flush=True)
    auc = summary["auc"]
    return math.nan if auc is None else float(auc)


def end_of_run(summary: dict, run_dir: str) -> str:
    """What a finished run prints: where it is, its score beside the maze's references, what comes next."""
    def fmt(x: float | None) -> str:
        return "n/a" if x is None else f"{x:.1f}"

    lines = [f"run directory: {run_dir}"]
    if summary["final_score"] is None:
        lines.append(summary.get("note", "no episode finished"))
    else:
        refs = [f"{name} {summary[key]:.1f}" for name, key in (("uniform random", "random_score"),
                                                               ("scripted controller", "scripted_score"))
                if summary.get(key) is not None]
        lines.append(f"final score {fmt(summary['final_score'])} per episode (AUC {fmt(summary['auc'])}) on "
                     f"{summary['maze']} after {summary['agent_steps']} agent steps"
                     + (f"; {', '.join(refs)}" if refs else ""))
    more = 2 * summary["agent_steps"]
    if summary["final_score"] is None:  # as many as the note suggests
        more = max(more, 4 * summary["window_agent_steps"])
    lines += [f"curve: {run_dir}/curve.png ({run_dir}/curve.csv)",
              "next:",
              f"  navrl-eval run_dir={run_dir}            # test episodes, latency, position decoding",
              f"  navrl-report {run_dir} --out {run_dir}/report   # figures and tables",
              f"  navrl-train hydra.run.dir={run_dir} trainer.total_steps={more}   # train on"]
    return "\n".join(lines)


def main() -> None:
    """The ``navrl-train`` console script."""
    register_resolvers()  # conf/launcher/ sizes parallel trials with navrl.* resolvers
    _app()


if __name__ == "__main__":
    main()
