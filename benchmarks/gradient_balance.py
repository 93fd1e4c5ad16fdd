"""How large each loss's gradient is on each part of an agent: does the auxiliary loss drown the RL one?

``python benchmarks/gradient_balance.py RUN_DIR [--batches 3]`` loads a run's checkpoint
(or a fresh agent with ``RUN_DIR`` = ``init`` and ``--maze``/``--agent``), collects
training batches as the ``batched`` trainer does, and prints, per batch, the gradient
norm of the RL loss (policy, value and entropy terms together) and of each loss term alone on the
encoder, the core (LSTMs), the heads. Under one Adam, whose step is normalised per
parameter by the running size of the summed gradient, a term whose gradient on a shared
part is k times larger gets about k times more of that part's update.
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
from navrl.train.run import build_agent

RL_TERMS = ("loss_objective", "loss_critic", "loss_entropy")
PARTS = ("encoder", "core", "policy_head", "value_head", "heads")


def norms(agent: torch.nn.Module, total: torch.Tensor) -> dict[str, float]:
    """Gradient norm of ``total`` on each part of the agent."""
    agent.zero_grad()
    total.backward(retain_graph=True)
    out = {}
    for part in PARTS:
        grads = [p.grad for n, p in agent.named_parameters() if n.startswith(part) and p.grad is not None]
        out[part] = round(float(torch.sqrt(sum((g ** 2).sum() for g in grads))), 4) if grads else 0.0
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", help="a navrl-train run directory, or 'init' for a fresh agent")
    parser.add_argument("--maze", default=None, help="with 'init': the maze (default the composed one)")
    parser.add_argument("--agent", default=None, help="with 'init': the agent")
    parser.add_argument("--batches", type=int, default=3)
    args = parser.parse_args()
    if args.run_dir == "init":
        overrides = [f"maze={args.maze}"] * bool(args.maze) + [f"agent={args.agent}"] * bool(args.agent)
        cfg = compose([*overrides, "progress=false"])
    else:
        cfg = TrainConfig.from_dict(json.loads((Path(args.run_dir) / "train_config.json").read_text()))
    cfg.num_workers = 1
    agent, _ = build_agent(cfg)
    if args.run_dir != "init":
        agent.load_state_dict(load_checkpoint(checkpoint_path(args.run_dir), agent=agent)["model"])
    loss = make_loss(agent, **cfg.loss)
    collector = make_collector(cfg, agent)
    try:
        for i, batch in zip(range(args.batches), collector):
            out = loss(batch.reshape(-1, cfg.chunk_len))
            values = {k: round(float(v.detach()), 4) for k, v in out.items() if k.startswith("loss_")}
            report = {"batch": i, "losses": values, "rl": norms(agent, sum(out[k] for k in RL_TERMS))}
            for k in values:  # each term alone, the RL ones too (is the policy term drowned by the entropy bonus?)
                report[k] = norms(agent, out[k])
            print(json.dumps(report))
    finally:
        collector.shutdown()


if __name__ == "__main__":
    main()
