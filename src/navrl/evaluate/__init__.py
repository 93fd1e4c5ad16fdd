"""Evaluation of a trained agent: the paper's metrics, figures and videos (SPEC section 6; docs/evaluation.md).

``evaluate(EvalConfig(run_dir=...))`` is what ``navrl-eval`` runs; the metrics
(``latency``, ``position_decoding``, ``loop_closure``, ``depth``) work on plain
arrays and recorded :class:`~navrl.evaluate.episodes.Episode` s.
"""

from navrl.evaluate.config import EvalConfig, EvalError
from navrl.evaluate.run import evaluate

__all__ = ["EvalConfig", "EvalError", "evaluate"]
