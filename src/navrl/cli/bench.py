"""``navrl-bench {env,model,train}``: throughput benchmarks, results as JSON.

    navrl-bench env      # agent steps/s of the maze env, one and two processes
    navrl-bench model    # forward+backward frames/s and acting steps/s of every agent
    navrl-bench train    # steady-state training agent steps/s per trainer, beside the env rate
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path


def _env(args: argparse.Namespace) -> dict:
    from navrl.bench.env import run

    return run(tuple(args.mazes), steps=args.steps, repeats=args.repeats, width=args.width, height=args.height)


def _model(args: argparse.Namespace) -> dict:
    from navrl.bench.model import run

    return run(None, names=args.agents)


def _train(args: argparse.Namespace) -> dict:
    from navrl.bench.train import run

    return run(tuple(args.trainers), maze=args.maze, steps=args.steps, repeats=args.repeats, width=args.width,
               height=args.height, overrides=tuple(args.overrides))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="navrl-bench", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    env = sub.add_parser("env", help="agent steps/s of the maze env, one and two processes")
    env.add_argument("--mazes", nargs="+", default=["static_small", "static_large"])
    env.add_argument("--steps", type=int, default=2000)
    env.add_argument("--repeats", type=int, default=5)
    env.add_argument("--width", type=int, default=84)
    env.add_argument("--height", type=int, default=84)
    env.set_defaults(fn=_env)
    model = sub.add_parser("model", help="forward+backward frames/s of every agent")
    model.add_argument("--agents", nargs="+", default=None, help="agent names (default: all)")
    model.set_defaults(fn=_model)
    train = sub.add_parser("train", help="steady-state training agent steps/s of each trainer, beside the env rate")
    train.add_argument("--trainers", nargs="+", default=["batched", "a3c"], choices=["batched", "a3c"])
    train.add_argument("--maze", default="tiny")
    train.add_argument("--steps", type=int, default=4000,
                       help="budget B in agent steps: each repeat trains B and 2B (and steps the env B per process)")
    train.add_argument("--repeats", type=int, default=3)
    train.add_argument("--width", type=int, default=84)
    train.add_argument("--height", type=int, default=84)
    train.add_argument("overrides", nargs="*", default=[],
                       help="navrl-train overrides for every trainer, e.g. trainer.device=cuda trainer.num_workers=15")
    train.set_defaults(fn=_train)
    for p in (env, model, train):
        p.add_argument("--out", default=None, help="JSON path (default benchmarks/results/<what>.json)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    result = args.fn(args)
    out = Path(args.out or f"benchmarks/results/{args.what}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    json.dump(result, sys.stdout, indent=2)
    print(f"\nwrote {out}")


if __name__ == "__main__":
    main()
