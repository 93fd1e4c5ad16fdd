"""Training or env throughput of this tree against another navrl tree, in alternating fresh processes.

``python benchmarks/paired.py --base-src DIR [--what train|env] [--maze static_small] [--steps 3000] [--pairs 5]``

Each pair runs, once with this tree and once with the tree whose ``src`` folder is
``--base-src``, each in a fresh process and in alternating order, either
``navrl.bench.train.training_steps_per_second`` (``--what train``, the default: the
steady-state rate of the configuration each tree's ``navrl-train trainer=batched
maze=MAZE`` composes, a ``B`` and a ``2B`` run, the difference in steps over the
difference in wall time) or ``navrl.bench.env.steps_per_second`` (``--what env``:
``navrl-bench env``'s one-process rate over ``B`` random agent steps). The other tree's
``src`` goes on ``PYTHONPATH``, so its workers import it too; its ``navrl/conf`` and
``navrl/assets`` must resolve there, e.g. as links to the tree's ``conf/`` and
``assets/``. The result (every pair, each side's median and the median of the per-pair
ratios) goes to ``--out`` as JSON. A side-by-side ratio is the firm figure on these
shared machines, whose speed drifts by tens of percent.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

_CHILD = {
    "train": """
import json, sys
from navrl.bench.train import train_config, training_steps_per_second
cfg = train_config("batched", maze=sys.argv[1], steps=int(sys.argv[2]))
print("RESULT", json.dumps(training_steps_per_second(cfg)))
""",
    "env": """
import json, sys
from navrl.bench.env import steps_per_second
print("RESULT", json.dumps({"agent_steps_per_s": steps_per_second(sys.argv[1], int(sys.argv[2]))}))
""",
}
_TIMED = {"train": "steady state of trainer=batched, alternating fresh processes",
          "env": "navrl.bench.env.steps_per_second (random actions, one process), alternating fresh processes"}


def _rate(what: str, src: str | None, maze: str, steps: int) -> float:
    env = dict(os.environ)
    if src is not None:
        env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.run([sys.executable, "-c", _CHILD[what], maze, str(steps)], env=env, capture_output=True,
                          text=True, cwd="/tmp", check=False)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    if proc.returncode or not lines:
        raise RuntimeError(f"benchmark process failed ({src or 'this tree'}):\n{proc.stderr[-3000:]}")
    return json.loads(lines[-1][len("RESULT "):])["agent_steps_per_s"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base-src", required=True, help="the other tree's src folder")
    parser.add_argument("--base-name", default=None, help="a label for it (e.g. its git commit)")
    parser.add_argument("--what", choices=sorted(_CHILD), default="train")
    parser.add_argument("--maze", default="static_small")
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--out", type=Path, default=None,
                        help="JSON path (default benchmarks/results/paired_<what>.json)")
    args = parser.parse_args()
    out = args.out or Path(f"benchmarks/results/paired_{args.what}.json")
    pairs = []
    for i in range(args.pairs):
        order = ("new", "base") if i % 2 == 0 else ("base", "new")
        pair = {side: _rate(args.what, None if side == "new" else args.base_src, args.maze, args.steps)
                for side in order}
        pair["ratio"] = pair["new"] / pair["base"]
        pairs.append({k: round(v, 3 if k == "ratio" else 1) for k, v in pair.items()})
        print(json.dumps(pairs[-1]), flush=True)
    result = {
        "what": args.what, "maze": args.maze, "steps": args.steps, "base": args.base_name or args.base_src,
        "timed": _TIMED[args.what],
        "pairs": pairs,
        "new_agent_steps_per_s": round(statistics.median(p["new"] for p in pairs), 1),
        "base_agent_steps_per_s": round(statistics.median(p["base"] for p in pairs), 1),
        "paired_ratio": round(statistics.median(p["ratio"] for p in pairs), 3),
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k != "pairs"}, indent=2))


if __name__ == "__main__":
    main()
