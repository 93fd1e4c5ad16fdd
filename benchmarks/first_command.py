"""The README's first command on many seeds, as a new user runs it: does it learn every time?

``python benchmarks/first_command.py [--check CHECK ...] [--out DIR]`` runs ``navrl-train``
(its defaults: Nav A3C+D2 on ``tiny``, ``trainer=batched`` with the async collector,
150k agent steps) once per run of each check, in ``DIR/<run>/`` (default
``benchmarks/results/learning/tiny-first-command``), and writes ``first_command.json``
and ``first_command.md`` there: per run its AUC, final score, wall time, policy lag
and chunks replaced, and whether the final is at least 4 x random (40 on ``tiny``).
A run with a ``summary.json`` is kept, so a call cut short goes on where it stopped;
``--table`` only rebuilds the table from the runs on disk.

Checks (``--check``, several allowed; default ``seeds``):

- ``seeds``: seeds 0-9 with the default collector, seed 0 twice more, seeds 0-4 with
  ``trainer.collector=sync``;
- ``slow-workers``, ``slow-learner``, ``slow-worker0``: seeds 0-4 with a delay injected
  for the measurement only (every worker's env steps, the learner's updates, or worker
  0's env steps alone), so that the workers run relatively slower or faster than the
  learner, or one faster than the other.

After a change to the trainer's or the agents' defaults, rerun ``--check seeds``.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "learning" / "tiny-first-command"
RANDOM, BAR = 10.0, 4.0  # tiny's uniform-random return (references.json) and the bar, in multiples of it
EARLY = 50_000  # agent steps of the early diagnostics

#: Delays of the slow checks: seconds per batched env step (a worker's 8 worlds take about 8 ms)
#: or per learner update (about 0.1 s on 2 cores).
DELAYS = {"slow-workers": ("env", 0.01), "slow-learner": ("learner", 0.1), "slow-worker0": ("worker0", 0.01)}


def runs(check: str) -> list[tuple[str, list[str]]]:
    """The (run name, navrl-train overrides) of a check."""
    if check == "seeds":
        return ([(f"async-seed{s}", [f"seed={s}"]) for s in range(10)]
                + [(f"async-seed0-r{k}", ["seed=0"]) for k in (2, 3)]
                + [(f"sync-seed{s}", [f"seed={s}", "trainer.collector=sync"]) for s in range(5)])
    if check in DELAYS:
        return [(f"{check}-seed{s}", [f"seed={s}"]) for s in range(5)]
    raise SystemExit(f"unknown check {check!r}; choose from seeds, {', '.join(DELAYS)}")


def train(out: Path, check: str, name: str, overrides: list[str]) -> None:
    """One run as the README runs it (a delay check runs it through this script's ``--child``)."""
    run_dir = out / name
    args = [*overrides, "progress=false", f"hydra.run.dir={run_dir}"]
    if check in DELAYS:
        kind, seconds = DELAYS[check]
        command = [sys.executable, __file__, "--child", f"{kind}:{seconds}", *args]
    else:
        command = [str(Path(sys.executable).with_name("navrl-train")), *args]
    print(f"{name}: {' '.join(command[1:] if check in DELAYS else ['navrl-train', *args])}", flush=True)
    started = time.monotonic()
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)  # the run's log: its train.log
    if done.returncode:
        raise SystemExit(f"{name} failed ({done.returncode}):\n{done.stderr[-3000:]}")
    print(f"{name}: done in {time.monotonic() - started:.0f} s", flush=True)


def early(run_dir: Path, until: int = EARLY) -> dict[str, float | None]:
    """A run's first ``until`` agent steps: return per episode, and the medians of its logged diagnostics.

    ``clipped`` is the share of logged updates whose gradient norm exceeded the clip (40).
    """
    points = [row for row in csv.DictReader(open(run_dir / "curve.csv")) if int(row["agent_steps"]) <= until]
    episodes = sum(int(r["episodes"]) for r in points)
    out: dict[str, float | None] = {
        "return": sum(float(r["mean_return"]) * int(r["episodes"]) for r in points) / episodes if episodes else None}
    for name in ("entropy", "explained_variance", "grad_norm"):
        path = run_dir / "logs" / "train" / "scalars" / f"{name}.csv"
        values = [float(v) for step, v in csv.reader(open(path)) if int(float(step)) <= until] if path.exists() else []
        out[name] = statistics.median(values) if values else None
        if name == "grad_norm":
            out["clipped"] = sum(v > 40.0 for v in values) / len(values) if values else None
    return out


def table(out: Path) -> dict:
    """``first_command.json`` and ``first_command.md`` from the runs in ``out``."""
    rows = []
    for summary_file in sorted(out.glob("*/summary.json")):
        s = json.loads(summary_file.read_text())
        name = summary_file.parent.name
        rows.append({"run": name, "auc": s["auc"], "final_score": s["final_score"], "wall_s": s["wall_s"],
                     "policy_lag_mean": s.get("policy_lag_mean"), "policy_lag_max": s.get("policy_lag_max"),
                     "chunks_replaced": s.get("chunks_replaced"), "chunks_learned": s.get("chunks_learned"),
                     "learned": s["final_score"] is not None and s["final_score"] >= BAR * RANDOM,
                     "early": early(summary_file.parent)})
    groups: dict[str, list[dict]] = {}
    for row in rows:
        groups.setdefault(re.sub(r"-?seed\d+(-r\d+)?$", "", row["run"]) or "all", []).append(row)  # async-seed0-r2: async
    summary = {group: {"runs": len(g), "learned": sum(r["learned"] for r in g),
                       "final_min": min(r["final_score"] or 0.0 for r in g),
                       "final_max": max(r["final_score"] or 0.0 for r in g)} for group, g in groups.items()}
    result = {"random_return": RANDOM, "bar": BAR * RANDOM, "groups": summary, "runs": rows}
    (out / "first_command.json").write_text(json.dumps(result, indent=2) + "\n")
    path = out.resolve()
    where = "" if path == OUT else f" --out {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}"
    lines = [f"Built by `python benchmarks/first_command.py --table{where}` from the runs here. A run learned when its "
             f"final score (the last full curve window, per episode) is at least {BAR:g} x random "
             f"({BAR * RANDOM:g}); scripted: 140.", "",
             "| runs | learned | final scores |",
             "|---|---|---|"]
    for group, g in summary.items():
        lines.append(f"| {group} | {g['learned']} of {g['runs']} | {g['final_min']:.1f}-{g['final_max']:.1f} |")
    lines += ["", f"Per run; the first {EARLY // 1000}k agent steps' return per episode, and the medians of their "
              "logged entropy, explained variance and gradient norm, with the share of those updates clipped:", "",
              "| run | AUC | final | wall (s) | policy lag mean / max (updates) | chunks replaced / learned "
              "| early return | entropy | explained variance | gradient norm | clipped |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        e = r["early"]
        first = " | ".join("-" if e[k] is None else f"{e[k]:.{d}f}" for k, d in
                           (("return", 1), ("entropy", 2), ("explained_variance", 2), ("grad_norm", 1), ("clipped", 2)))
        lag = "-" if r["policy_lag_mean"] is None else f"{r['policy_lag_mean']:.2f} / {r['policy_lag_max']}"
        chunks = "-" if r["chunks_learned"] is None else f"{r['chunks_replaced']} / {r['chunks_learned']}"
        auc, final = (("-" if v is None else f"{v:.1f}") for v in (r["auc"], r["final_score"]))
        lines.append(f"| {r['run']} | {auc} | {final} | {r['wall_s']:.0f} | {lag} | {chunks} | {first} |")
    (out / "first_command.md").write_text("\n".join(lines) + "\n")
    return result


# ------------------------------------------------------------------ injected for the measurement only
def _delayed_worker_env(maze, seed, env_kwargs, transform, num_envs=None):
    """``make_worker_env`` whose env sleeps after every step (in the collector's worker process)."""
    from torchrl.envs import Transform

    from navrl.train.run import make_worker_env

    class Sleep(Transform):
        def _step(self, tensordict, next_tensordict):
            time.sleep(seconds)
            return next_tensordict

    kind, seconds = os.environ["NAVRL_DELAY"].split(":")
    seconds = float(seconds)
    env = make_worker_env(maze, seed, env_kwargs, transform, num_envs)
    run_seed = int(os.environ["NAVRL_DELAY_SEED"])
    worker = ((seed - run_seed * 1_000_003) % 10_007) // max(num_envs or 1, 1)  # navrl.train.run.env_seed
    if kind == "env" or (kind == "worker0" and worker == 0):
        env.append_transform(Sleep())
    return env


def child(delay: str, overrides: list[str]) -> None:
    """``navrl-train overrides`` with ``delay`` (``env:S``, ``worker0:S`` or ``learner:S``) injected.

    ``init_seed:N`` instead draws the agent's initial parameters from seed N, the rest
    of the run (envs, actions) from the run's seed: which of the two decides a failure.
    """
    import torch

    import navrl.train.batched as batched
    from navrl.cli.train import main

    kind, seconds = delay.split(":")
    seed = next((int(o.split("=", 1)[1]) for o in overrides if o.startswith("seed=")), 0)
    os.environ["NAVRL_DELAY"], os.environ["NAVRL_DELAY_SEED"] = delay, str(seed)
    if kind == "init_seed":
        build = batched.build_agent

        def build_agent(cfg):
            state = torch.random.get_rng_state()
            torch.manual_seed(int(seconds))
            try:
                return build(cfg)
            finally:
                torch.random.set_rng_state(state)

        batched.build_agent = build_agent
    elif kind == "learner":
        update = batched._update

        def slow_update(*args, **kwargs):
            time.sleep(float(seconds))
            return update(*args, **kwargs)

        batched._update = slow_update
    else:
        batched.make_worker_env = _delayed_worker_env
    sys.argv = [sys.argv[0], *overrides]
    main()


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="append", default=None, help="seeds (default) or a slow-* check")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--table", action="store_true", help="only rebuild the table from the runs on disk")
    parser.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args, rest = parser.parse_known_args(argv)
    if args.child:
        child(args.child, rest)
        return
    if not args.table:
        for check in args.check or ["seeds"]:
            for name, overrides in runs(check):
                if not (args.out / name / "summary.json").exists():
                    train(args.out, check, name, overrides)
    result = table(args.out)
    for group, g in result["groups"].items():
        print(f"{group}: {g['learned']} of {g['runs']} learned (finals {g['final_min']:.1f}-{g['final_max']:.1f})")


if __name__ == "__main__":
    main()
