"""Loop-closure precision, recall and F1 on known TP / FP / FN patterns."""

from __future__ import annotations

import numpy as np
import pytest

from navrl.evaluate.loop_closure import FN, FP, TN, TP, loop_closure_scores, outcomes


def _pattern(tp: int, fp: int, fn: int, tn: int) -> tuple[np.ndarray, np.ndarray]:
    target = np.array([1] * tp + [0] * fp + [1] * fn + [0] * tn)
    prob = np.array([0.9] * tp + [0.7] * fp + [0.2] * fn + [0.1] * tn)
    order = np.random.default_rng(0).permutation(len(target))  # the order does not matter
    return target[order], prob[order]


def test_known_pattern_gives_known_scores() -> None:
    out = loop_closure_scores(*_pattern(tp=6, fp=2, fn=4, tn=20))
    assert (out["loop_closure_tp"], out["loop_closure_fp"], out["loop_closure_fn"]) == (6, 2, 4)
    assert out["loop_closure_precision"] == pytest.approx(0.75)
    assert out["loop_closure_recall"] == pytest.approx(0.6)
    assert out["loop_closure_f1"] == pytest.approx(2 * 0.75 * 0.6 / (0.75 + 0.6))
    assert out["loop_closure_steps"] == 32 and out["loop_closure_reason"] is None


def test_outcome_codes_and_the_strict_threshold() -> None:
    codes = outcomes(np.array([1, 0, 1, 0, 1]), np.array([0.8, 0.8, 0.3, 0.3, 0.5]))
    assert codes.tolist() == [TP, FP, FN, TN, FN]  # P = 0.5 exactly is not a detection


def test_perfect_detector_scores_one() -> None:
    out = loop_closure_scores(*_pattern(tp=5, fp=0, fn=0, tn=5))
    assert out["loop_closure_precision"] == out["loop_closure_recall"] == out["loop_closure_f1"] == 1.0


def test_undefined_scores_are_none_with_a_reason() -> None:
    silent = loop_closure_scores(*_pattern(tp=0, fp=0, fn=3, tn=5))
    assert silent["loop_closure_precision"] is None and silent["loop_closure_recall"] == 0.0
    assert silent["loop_closure_f1"] == 0.0 and "never fired" in silent["loop_closure_reason"]
    empty = loop_closure_scores(*_pattern(tp=0, fp=0, fn=0, tn=5))
    assert empty["loop_closure_f1"] is None and empty["loop_closure_recall"] is None
    assert "no loop closure" in empty["loop_closure_reason"]


def test_threshold_free_scores_rank_loop_closures() -> None:
    target = np.array([0, 0, 0, 0, 1, 1])
    ranked = loop_closure_scores(target, np.array([0.1, 0.2, 0.2, 0.3, 0.4, 0.45]))
    assert ranked["loop_closure_f1"] == 0.0  # never above 0.5 ...
    assert ranked["loop_closure_roc_auc"] == 1.0 and ranked["loop_closure_average_precision"] == 1.0  # ... but ranked
    assert ranked["loop_closure_positive_rate"] == pytest.approx(1 / 3)
    reversed_ = loop_closure_scores(target, np.array([0.9, 0.8, 0.7, 0.6, 0.1, 0.2]))
    assert reversed_["loop_closure_roc_auc"] == 0.0
    assert loop_closure_scores(np.zeros(4), np.full(4, 0.1))["loop_closure_roc_auc"] is None
