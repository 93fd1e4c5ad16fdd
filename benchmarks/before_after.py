"""Learning on the earlier (thick-walled) world beside DeepMind Lab's scale: take-off and AUC per run.

``python benchmarks/before_after.py OLD_DIR NEW_DIR [--out FILE.md]`` reads the
``learning.json`` of two result directories of ``benchmarks/learning.py`` (the same
maze, agents and seeds) and writes a markdown table: per agent and seed, the take-off
step (``navrl.report.takeoff.takeoff_step`` at 5 x the random score measured in that
directory, each world against its own), the step it first reaches half of that world's
scripted score, and the AUC and final score, also as a
fraction of that world's scripted score, which puts the two worlds' scales side by side.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from navrl.report.takeoff import TAKEOFF_FACTOR, takeoff_step

#: The second bar, a fraction of each world's scripted score: the same level of play on both scales.
HALF = 0.5


def _rows(path: Path) -> tuple[dict, dict[tuple[str, int], dict]]:
    data = json.loads((path / "learning.json").read_text())
    return data, {(run["agent"], int(run["seed"])): run for run in data["runs"]}


def _takeoff(run: dict, threshold: float) -> int | None:
    curve = run["curve"]
    steps = np.array([point[0] for point in curve])
    values = np.array([point[1] for point in curve])
    return takeoff_step(steps, values, threshold)


def _steps(value: int | None) -> str:
    return "never" if value is None else f"{value / 1000:.0f}k"


def table(old_dir: Path, new_dir: Path) -> str:
    old, old_runs = _rows(old_dir)
    new, new_runs = _rows(new_dir)
    lines = [
        f"Earlier world: `{old_dir}` (random {old['random_return']:.2f}, scripted {old['scripted_return']:.1f}); "
        f"DeepMind Lab's scale: `{new_dir}` (random {new['random_return']:.2f}, "
        f"scripted {new['scripted_return']:.1f}). Take-off: the first 50k agent steps averaging "
        f"{TAKEOFF_FACTOR:g} x that world's random score; half scripted: the first 50k averaging half "
        "that world's scripted score (a bar on the same scale in both worlds).",
        "",
        "| agent | seed | take-off, earlier | take-off, DMLab scale | half scripted, earlier "
        "| half scripted, DMLab scale | AUC, earlier | AUC, DMLab scale "
        "| final (% of scripted), earlier | final (% of scripted), DMLab scale |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for key in sorted(set(old_runs) | set(new_runs)):
        cells = []
        for data, runs in ((old, old_runs), (new, new_runs)):
            run = runs.get(key)
            if run is None:
                cells.append(("-", "-", "-", "-"))
                continue
            scripted = data["scripted_return"]
            cells.append((_steps(_takeoff(run, TAKEOFF_FACTOR * data["random_return"])),
                          _steps(_takeoff(run, HALF * scripted)), f"{run['auc']:.1f}",
                          f"{run['final_score']:.1f} ({100 * run['final_score'] / scripted:.0f} %)"))
        (t0, h0, a0, f0), (t1, h1, a1, f1) = cells
        lines.append(f"| {key[0]} | {key[1]} | {t0} | {t1} | {h0} | {h1} | {a0} | {a1} | {f0} | {f1} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    text = table(args.old, args.new)
    if args.out:
        args.out.write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()
