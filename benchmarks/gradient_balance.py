"""How large each loss's gradient is on each part of an agent: does the auxiliary loss drown the RL one?

``python benchmarks/gradient_balance.py RUN_DIR [--batches 3]`` loads a run's checkpoint
(or a fresh agent with ``RUN_DIR`` = ``init`` and ``--maze``/``--agent``), collects
training batches as the ``batched`` trainer does, and prints, per batch, the gradient
norm of the RL loss (policy, value and entropy terms together) and of each loss term alone on the
encoder, the core (LSTMs), the heads. Under one Adam, whose step is normalised per
parameter by the running size of the summed gradient, a term whose gradient on a shared
part is k times larger gets about k times more of that part's update.

A last line (``"mean over batches"``) gives the norm of each term's gradient averaged
over the batches, beside the mean of its per-batch norms: what survives averaging is
the consistent part of a term, which is what many updates add up to. For a term that is
all noise the ratio of the two falls as one over the square root of the batch count; an
entropy bonus, which pulls the same way in every batch, keeps it near one.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from navrl.objectives import make_loss
from navrl.train import TrainConfig, compose
from navrl.train.batched import make_collector
from navrl.train.checkpoint import checkpoint_path, load_checkpoint
from navrl.train.config import CONFIG_FILE
from navrl.train.run import build_agent

RL_TERMS = ("loss_objective", "loss_critic", "loss_entropy")
PARTS = ("encoder", "core", "policy_head", "value_head", "heads")


def gradients(agent: torch.nn.Module, total: torch.Tensor) -> dict[str, torch.Tensor]:
    """The gradient of ``total`` on every parameter that gets one, by name."""
    agent.zero_grad()
    total.backward(retain_graph=True)
    return {n: p.grad.detach().clone() for n, p in agent.named_parameters() if p.grad is not None}


def part_norms(grads: dict[str, torch.Tensor]) -> dict[str, float]:
    """Norm of ``grads`` on each part of the agent (0 where the part gets none)."""
    out = {}
    for part in PARTS:
        sq = [(g ** 2).sum() for n, g in grads.items() if n.startswith(part)]
        out[part] = round(float(torch.sqrt(sum(sq))), 4) if sq else 0.0
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", help="a navrl-train run directory, or 'init' for a fresh agent")
    parser.add_argument("--maze", default=None, help="with 'init': the maze (default the composed one)")
    parser.add_argument("--agent", default=None, help="with 'init': the agent")
    parser.add_argument("--batches", type=int, default=3)
    args = parser.parse_args()
    if args.batches < 1:
        parser.error(f"--batches must be at least 1, got {args.batches}")
    if args.run_dir == "init":
        overrides = [f"maze={args.maze}"] * bool(args.maze) + [f"agent={args.agent}"] * bool(args.agent)
        cfg = compose([*overrides, "progress=false"])
    else:
        cfg = TrainConfig.from_dict(json.loads((Path(args.run_dir) / CONFIG_FILE).read_text()))
    cfg.num_workers = 1
    agent, _ = build_agent(cfg)
    if args.run_dir != "init":
        agent.load_state_dict(load_checkpoint(checkpoint_path(args.run_dir), agent=agent)["model"])
    loss = make_loss(agent, **cfg.loss)
    collector = make_collector(cfg, agent)
    sums: dict[str, dict[str, torch.Tensor]] = {}   # term -> parameter -> gradient summed over the batches
    reports = []
    try:
        for i, batch in zip(range(args.batches), collector):
            out = loss(batch.reshape(-1, cfg.chunk_len))
            values = {k: round(float(v.detach()), 4) for k, v in out.items() if k.startswith("loss_")}
            terms = {"rl": sum(out[k] for k in RL_TERMS)}
            terms.update((k, out[k]) for k in values)  # each term alone (is the policy term drowned by the entropy bonus?)
            report = {"batch": i, "losses": values}
            for name, term in terms.items():
                grads = gradients(agent, term)
                report[name] = part_norms(grads)
                total = sums.setdefault(name, {})
                for n, g in grads.items():
                    total[n] = total[n] + g if n in total else g
            reports.append(report)
            print(json.dumps(report))
    finally:
        collector.shutdown()
    batches = len(reports)
    mean = {}
    for name, total in sums.items():
        of_mean = part_norms({n: g / batches for n, g in total.items()})
        mean[name] = {part: {"norm_of_mean": v,
                             "mean_norm": round(sum(r[name][part] for r in reports) / batches, 4)}
                      for part, v in of_mean.items() if v}
    print(json.dumps({"mean over batches": batches, **mean}))


if __name__ == "__main__":
    main()
