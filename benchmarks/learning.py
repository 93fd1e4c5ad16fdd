"""Learning benchmark: does training rise above a random policy, and which agent learns best?

``python benchmarks/learning.py --maze M [--agents a,b] [--seeds 0,1] [--steps N] [OVERRIDES...]``
trains each agent (default Nav A3C+D2, Nav A3C, FF A3C) and seed as ``navrl-train
maze=M agent=A seed=S trainer.total_steps=N OVERRIDES...`` would (default
``trainer=batched`` and its budget), measures a uniform-random policy's and the
scripted controller's return on the same maze, and writes under ``--out`` (default
``benchmarks/results/learning/<maze>``): one run directory per agent and seed
(curve.csv, summary.json, ...), ``learning.json`` (``maze``, ``steps``,
``random_return``, ``scripted_return`` and ``runs``: every run's agent, seed, AUC,
final score, wall time and curve) and ``learning.png`` (the curves against the random
and scripted returns). A call that runs a subset merges its runs into the file
(replacing runs of the same agent and seed), so a table can be built over several
sittings; a run cut short resumes from its checkpoint when the call is repeated, and
a finished run whose checkpoint is gone (a clone of committed results) is kept as it
is rather than trained again.
The paper's reward-clipped "*" agents: ``--agents nav_a3c agent.options.reward_clip=true``
(labelled ``nav_a3c*`` in ``learning.json``, run directory ``nav_a3c-clip-seedS``).
Budgets: at about 1000 agent steps/s here (84 x 84), a run of 150k agent steps takes
about 2.5 minutes.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import torch  # noqa: E402

import navrl  # noqa: E402
from navrl import keys  # noqa: E402
from navrl.envs.controller import run_episode  # noqa: E402
from navrl.report.names import agent_label  # noqa: E402
from navrl.train import TrainConfig, compose, train  # noqa: E402
from navrl.train.checkpoint import checkpoint_path  # noqa: E402
from navrl.train.curve import summary_path  # noqa: E402

AGENTS = ("nav_a3c_d2", "nav_a3c", "ff_a3c")


def random_return(maze: str, episodes: int, *, seed: int = 0, **env_kwargs) -> float:
    """Mean return per episode of uniform-random actions."""
    env = navrl.make_env(maze, seed=seed, **env_kwargs)
    torch.manual_seed(seed)
    steps = episodes * math.ceil(env.episode_steps / env.config.action_repeat)
    data = env.rollout(steps, break_when_any_done=False)
    env.close()
    n = int(data["next", keys.DONE].sum())
    return float(data["next", keys.REWARD].sum()) / max(n, 1)


def scripted_return(maze: str, episodes: int, *, seed: int = 0, **env_kwargs) -> float:
    """Mean return per episode of the scripted shortest-path controller (the best a maze allows)."""
    env = navrl.make_env(maze, seed=seed, **env_kwargs)
    score = sum(run_episode(env)["score"] for _ in range(episodes)) / episodes
    env.close()
    return score


def train_config(agent: str, seed: int, overrides: list[str]) -> TrainConfig:
    """The config ``navrl-train agent=AGENT seed=SEED OVERRIDES...`` would run."""
    return compose([f"agent={agent}", f"seed={seed}", "progress=false", *overrides])


def run_name(cfg: TrainConfig) -> tuple[str, str]:
    """The run's label in ``learning.json`` (the paper's ``*`` when it clips rewards) and its directory."""
    label = agent_label(cfg.agent.name, cfg.agent.options)
    return label, f"{label.replace('*', '-clip')}-seed{cfg.seed}"


def finished_without_checkpoint(cfg: TrainConfig, run_dir: Path) -> dict | None:
    """The summary of a run that reached ``cfg.total_steps`` and has no checkpoint left, else ``None``.

    Such a run cannot be resumed; ``train`` refuses it, and a call over several runs keeps it.
    """
    path = summary_path(run_dir)
    if checkpoint_path(run_dir).exists() or not path.exists():
        return None
    summary = json.loads(path.read_text())
    if int(summary.get("agent_steps", 0)) < cfg.total_steps:
        return None
    print(f"{run_dir}: finished at {summary['agent_steps']} agent steps and without its checkpoint; kept")
    return summary


def run(out: Path, *, agents: tuple[str, ...] = AGENTS, seeds: tuple[int, ...] = (0, 1),
        overrides: tuple[str, ...] = ("maze=tiny", "trainer=batched")) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    probe = train_config(agents[0], seeds[0], list(overrides))
    path = out / "learning.json"
    result: dict = json.loads(path.read_text()) if path.exists() else {}
    if result and (result.get("maze"), result.get("steps")) != (probe.maze.name, probe.total_steps):
        raise SystemExit(f"{path} holds runs of maze={result.get('maze')} with {result.get('steps')} steps; "
                         f"use another --out for maze={probe.maze.name} with {probe.total_steps}")
    if not result:
        result = {
            "maze": probe.maze.name, "steps": probe.total_steps, "window": probe.curve_window,
            "random_return": random_return(probe.maze.name, 40, **probe.maze.kwargs()),
            "scripted_return": scripted_return(probe.maze.name, 10, **probe.maze.kwargs()), "runs": [],
        }
    for agent in agents:
        for seed in seeds:
            cfg = train_config(agent, seed, list(overrides))
            label, name = run_name(cfg)
            run_dir = out / name
            summary = finished_without_checkpoint(cfg, run_dir) or train(cfg, run_dir)
            with (run_dir / "curve.csv").open() as f:
                curve = [(int(r["agent_steps"]), float(r["mean_return"])) for r in csv.DictReader(f)]
            result["runs"] = [r for r in result["runs"] if (r["agent"], r["seed"]) != (label, seed)]
            result["runs"].append({"agent": label, "seed": seed, "auc": summary["auc"],
                                   "final_score": summary["final_score"], "wall_s": summary["wall_s"],
                                   "overrides": list(overrides), "curve": curve})
            # after every run, so an interrupted benchmark keeps what it measured (rerunning resumes)
            (out / "learning.json").write_text(json.dumps(result, indent=2) + "\n")
            plot(result, out / "learning.png")
    return result


def plot(result: dict, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(7, 4), dpi=120)
    colours = dict(zip(AGENTS, ("tab:red", "tab:orange", "tab:blue")))
    for r in result["runs"]:
        xs, ys = zip(*r["curve"]) if r["curve"] else ((), ())
        auc = "n/a" if r["auc"] is None or math.isnan(r["auc"]) else f"{r['auc']:.1f}"
        ax.plot(xs, ys, color=colours.get(r["agent"].rstrip("*"), "grey"), alpha=0.8,
                linestyle="--" if r["agent"].endswith("*") else "-",
                label=f"{r['agent']} seed {r['seed']} (AUC {auc})")
    ax.axhline(result["random_return"], color="black", linestyle="--", label="uniform random")
    if "scripted_return" in result:
        ax.axhline(result["scripted_return"], color="black", linestyle=":", label="scripted controller")
    ax.set_xlabel("agent steps")
    ax.set_ylabel(f"mean return per episode (windows of {result['window']} steps)")
    ax.set_title(f"learning on {result['maze']}")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """The command line; navrl-train overrides may come before, between or after the options."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maze", default="tiny")
    parser.add_argument("--steps", type=int, default=None, help="agent steps per run (default: the trainer's)")
    parser.add_argument("--out", type=Path, default=None, help="default benchmarks/results/learning/<maze>")
    parser.add_argument("--agents", default=",".join(AGENTS), help="comma-separated agent names")
    parser.add_argument("--seeds", default="0,1", help="comma-separated seeds")
    parser.add_argument("overrides", nargs="*", default=["trainer=batched"],
                        help="navrl-train overrides, e.g. trainer.optimizer=adam loss.entropy_coeff=1e-2")
    return parser.parse_intermixed_args(argv)


if __name__ == "__main__":
    args = parse_args()
    overrides = [f"maze={args.maze}", *args.overrides]
    if args.steps is not None:
        overrides.append(f"trainer.total_steps={args.steps}")
    res = run(args.out or Path("benchmarks/results/learning") / args.maze, agents=tuple(args.agents.split(",")),
              seeds=tuple(int(x) for x in args.seeds.split(",")), overrides=tuple(overrides))
    print(json.dumps({k: v for k, v in res.items() if k != "runs"}, indent=2))
    for r in res["runs"]:
        print(r["agent"], r["seed"], "auc", r["auc"], "final", r["final_score"])
