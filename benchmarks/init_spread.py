"""How much an untrained agent's activations depend on what it sees, per initialisation and seed.

``python benchmarks/init_spread.py [--seeds 0-9] [--out FILE]`` records one rollout of
a uniform-random policy on ``tiny`` (8 worlds x 120 agent steps, 84 x 84), then, for
each initialisation (``orthogonal``, ``torch``) and seed, builds Nav A3C+D2 and runs it
over those frames. It writes (default
``benchmarks/results/learning/tiny-first-command-init/init_spread.json``) per seed:
the share of encoder features that are zero on every frame (``dead_features``), the
mean over features of their standard deviation across frames (``feature_spread``),
the same for the top LSTM's output (``hidden_spread``) and for the policy logits
(``logit_spread``), and the initial policy's mean entropy.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch
from torchrl.envs import TransformedEnv
from torchrl.modules import set_recurrent_mode

import navrl
from navrl import keys
from navrl.models import make_agent

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "learning" / "tiny-first-command-init" / "init_spread.json"
ENV = {"width": 84, "height": 84}


def frames(worlds: int = 8, steps: int = 120, seed: int = 999):
    """A uniform-random rollout's inputs, ``[worlds, steps]``, each row starting an episode."""
    env = navrl.make_env("tiny", seed=seed, num_envs=worlds, **ENV)
    env = TransformedEnv(env, make_agent("nav_a3c_d2", env).make_transform())  # is_init and zero LSTM states
    torch.manual_seed(seed)
    data = env.rollout(steps, break_when_any_done=False)
    env.close()
    inputs = data.exclude("next").clone()
    inputs[keys.IS_INIT][:, 0] = True
    return inputs


def spread(init: str, seed: int, inputs) -> dict[str, float]:
    probe = navrl.make_env("tiny", seed=0, **ENV)
    torch.manual_seed(seed)
    agent = make_agent("nav_a3c_d2", probe, init=init)
    probe.close()
    x = inputs.clone()
    with torch.no_grad(), set_recurrent_mode(True):
        out = agent(x)
    f = out[keys.FEATURES].flatten(0, 1)
    h = out[keys.HIDDEN].flatten(0, 1)
    logits = out[keys.LOGITS].flatten(0, 1)
    p = torch.softmax(logits, -1)
    return {"dead_features": round(float((f.max(0).values <= 0).float().mean()), 4),
            "feature_spread": round(float(f.std(0).mean()), 5),
            "hidden_spread": round(float(h.std(0).mean()), 5),
            "logit_spread": round(float(logits.std(0).mean()), 5),
            "entropy": round(float(-(p * p.log()).sum(-1).mean()), 4)}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-9", help="a range a-b or comma-separated seeds")
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args(argv)
    if "-" in args.seeds:
        lo, hi = (int(x) for x in args.seeds.split("-"))
        seeds = list(range(lo, hi + 1))
    else:
        seeds = [int(s) for s in args.seeds.split(",")]
    inputs = frames()
    result = {init: {str(s): spread(init, s, inputs) for s in seeds} for init in ("orthogonal", "torch")}
    for init, per_seed in result.items():
        values = [v["feature_spread"] for v in per_seed.values()]
        print(f"{init}: feature spread {min(values):.4f}-{max(values):.4f} over seeds {seeds[0]}-{seeds[-1]}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
