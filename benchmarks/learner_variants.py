"""The learner's update under each candidate speed-up, timed side by side in one process.

``python benchmarks/learner_variants.py [--maze static_small] [--agent nav_a3c_d2] [--rounds 8] [--out FILE]``

One update is what the ``batched`` learner does per batch (forward and backward of
the composed loss, gradient clipping, Adam's step) on a real ``[16, 10]`` batch that
the agent's actor collected (:func:`navrl.bench.costs.training_batch`). Each
variant has its own copy of the agent, starting from the same weights; the variants
take turns, ``--rounds`` times, and each turn times 5 updates after one warm-up, so
a slow spell of a shared machine falls on all of them alike. Reported: each
variant's median ms per update, and its ratio to ``baseline`` (median of the
per-round ratios).

Variants:
- ``baseline``: the trainer's update at one thread (the learner's share while the
  collector's workers run);
- ``two_threads``: the same at two threads (a sync collector's workers wait during
  the update, so the trainer gives it every core); on a machine whose cores are
  busy with other work, two OpenMP threads wait on each other and this variant
  runs several times slower, so time it on an otherwise idle machine;
- ``channels_last``: the encoder's conv weights in channels-last memory format
  (its input, uint8 ``(B, H, W, 3)`` permuted, already is);
- ``compiled_encoder``: ``torch.compile`` of the encoder module (inductor, CPU);
- ``compiled_loss``: ``torch.compile`` of the composed loss's forward.
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import time
from pathlib import Path

import torch

import navrl
from navrl.bench.costs import training_batch
from navrl.bench.train import train_config
from navrl.models import make_agent
from navrl.objectives import CompositeLoss, make_loss
from navrl.train.batched import make_optimizer
from navrl.train.run import resolve_workers


def _variant(name: str, agent, cfg):
    """(the update function, its thread count) for ``name`` on its own copy of ``agent``."""
    agent = copy.deepcopy(agent)
    loss = make_loss(agent, seed=cfg.seed, **cfg.loss)
    threads = 2 if name == "two_threads" else 1
    if name == "channels_last":
        agent.encoder.module.conv.to(memory_format=torch.channels_last)
    if name == "compiled_encoder":
        agent.encoder.module = torch.compile(agent.encoder.module)
    forward = torch.compile(loss) if name == "compiled_loss" else loss
    params = [p for p in agent.parameters() if p.requires_grad]
    optimizer = make_optimizer(cfg, params)
    scale = cfg.chunk_len

    def update(data) -> None:
        optimizer.zero_grad(set_to_none=True)
        (CompositeLoss.total(forward(data)) * scale).backward()
        torch.nn.utils.clip_grad_norm_(params, cfg.max_grad_norm)
        optimizer.step()

    return update, threads


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--maze", default="static_small")
    parser.add_argument("--agent", default="nav_a3c_d2")
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--variants", default="baseline,two_threads,channels_last,compiled_encoder,compiled_loss")
    parser.add_argument("--out", default="benchmarks/results/learner_variants.json")
    args = parser.parse_args()

    cfg = train_config("batched", maze=args.maze, steps=1000, overrides=[f"agent={args.agent}"])
    torch.manual_seed(0)
    probe = navrl.make_env(cfg.maze.name, seed=0, **cfg.env_kwargs())
    agent = make_agent(cfg.agent.name, probe, **cfg.agent.options)
    probe.close()
    rows = resolve_workers(cfg.num_workers) * cfg.envs_per_worker
    torch.set_num_threads(1)
    data = training_batch(cfg, agent, rows)
    names = args.variants.split(",")
    variants, failed = {}, {}
    for name in names:
        try:
            update, threads = _variant(name, agent, cfg)
            torch.set_num_threads(threads)
            update(data.clone())  # warm-up (and compilation)
            variants[name] = (update, threads)
        except Exception as err:  # a variant torch cannot build here is reported, not fatal
            failed[name] = f"{type(err).__name__}: {str(err)[:300]}"
    times = {name: [] for name in variants}
    for _ in range(args.rounds):
        for name, (update, threads) in variants.items():
            torch.set_num_threads(threads)
            update(data.clone())
            start = time.perf_counter()
            for _ in range(5):
                update(data.clone())
            times[name].append(1000 * (time.perf_counter() - start) / 5)
    result = {
        "maze": args.maze, "agent": args.agent, "batch": [rows, cfg.chunk_len], "rounds": args.rounds,
        "timed": "ms per learner update (forward, backward, clip, Adam step), median over rounds",
        "variants": {
            name: {
                "threads": variants[name][1],
                "ms_per_update": round(statistics.median(t), 2),
                "runs": [round(x, 2) for x in t],
                "ratio_to_baseline": round(statistics.median(b / x for b, x in zip(times["baseline"], t)), 3)
                if "baseline" in times else None,
            }
            for name, t in times.items()
        },
        "failed": failed,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    for name, v in result["variants"].items():
        print(f"{name:18s} {v['ms_per_update']:8.2f} ms  speed-up {v['ratio_to_baseline']}")
    for name, err in failed.items():
        print(f"{name:18s} failed: {err}")


if __name__ == "__main__":
    main()
