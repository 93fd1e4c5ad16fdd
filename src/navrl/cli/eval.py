"""``navrl-eval``: the Hydra app that tests a trained run (SPEC sections 6 and 8; docs/evaluation.md).

    navrl-eval run_dir=runs/tiny/nav_a3c_d2/2026-01-01_00-00-00 episodes=100
    navrl-eval run_dir=RUN episodes=20 policy=greedy out=/tmp/eval video=false

The options are ``conf/eval.yaml`` (fields of :class:`navrl.evaluate.config.EvalConfig`).
It writes ``eval.json`` and the figures and video, and prints the headline numbers.
A bad input (no checkpoint, a corrupt one, an unknown agent, ``episodes=0``, an
unknown policy) exits with status 1 and one line naming the problem and the fix.
"""

from __future__ import annotations

import sys

import hydra
from omegaconf import DictConfig, OmegaConf

USAGE = "navrl-eval run_dir=RUN_DIR [episodes=100] [policy=sample|greedy] [out=DIR] (docs/evaluation.md)"


def summary_line(result: dict) -> str:
    """The headline numbers of an ``eval.json``, one line."""
    def fmt(x, spec=".3g"):
        return "n/a" if x is None else format(x, spec)

    pct = result.get("score_pct_scripted")
    return (f"score {fmt(result['score'])} ({'n/a' if pct is None else format(pct, '.0f') + '%'} of scripted "
            f"{fmt(result.get('score_scripted'))}, "
            f"random {fmt(result.get('score_random'))}"
            + (f"; {fmt(result.get('score_pct_human'), '.0f')}% of human {fmt(result.get('score_human'))}"
               if result.get("score_human") is not None else "")
            + f"), goals {result['goals']}/{result['episodes']}, "
            f"latency 1:>1 {fmt(result['latency_first_s'])} s : {fmt(result['latency_later_s'])} s, "
            + (f"goal's arm first {fmt(result['arm_choice_first'], '.0%')} : "
               f"{fmt(result['arm_choice_later'], '.0%')}, " if result.get("arm_choice_later") is not None else "")
            + f"position acc {fmt(result['position_accuracy'])} (chance {fmt(result['position_chance'])}), "
            f"loop-closure F1 {fmt(result['loop_closure_f1'])}, depth acc {fmt(result['depth_accuracy'])}")


@hydra.main(version_base="1.3", config_path="pkg://navrl.conf", config_name="eval")
def _app(conf: DictConfig) -> None:
    from navrl.evaluate.config import EvalConfig, EvalError
    from navrl.evaluate.run import evaluate

    if OmegaConf.is_missing(conf, "run_dir"):
        raise SystemExit(f"navrl-eval: run_dir is required: {USAGE}")
    values = OmegaConf.to_container(conf, resolve=True)
    try:
        result = evaluate(EvalConfig.from_dict(values))
    except EvalError as err:
        raise SystemExit(f"navrl-eval: {err}") from None
    sys.stdout.write(f"navrl-eval: {summary_line(result)}\nnavrl-eval: wrote {result['json_path']} "
                     f"and {len(result['files'])} files in {result['out_dir']} ({result['wall_s']:.0f} s)\n")


def main() -> None:
    """The ``navrl-eval`` console script (importing navrl picks headless EGL rendering)."""
    _app()


if __name__ == "__main__":
    main()
