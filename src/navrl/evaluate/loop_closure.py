"""Loop-closure detection scores (paper, section 3.2 and section 5: F1 0.83 on Random Goal 2).

The target ``l_t`` is the env's label (``navrl.envs.labels.LoopClosureLabeler``: p_t
within eta1 = 1 square of an earlier p_t' since the last spawn, with some p_t''
between them farther than eta2 = 2 squares). The detector fires when the L head's
softmax gives P(l_t = 1) > 0.5. Precision, recall and F1 count every step of the
test episodes together:

    precision = TP / (TP + FP),  recall = TP / (TP + FN),  F1 = 2 TP / (2 TP + FP + FN)

Each is None, with a reason, when its denominator is 0 (F1 only when there is no
positive at all, neither a label nor a detection): an undefined score is not 0.

A weakly trained head on rare loop closures (a few % of steps) may never pass 0.5;
whether its probabilities still rank loop closures above other steps shows in two
threshold-free scores beside F1: the average precision (area under the
precision-recall curve; chance is the positive rate) and the ROC AUC (chance 0.5).
"""

from __future__ import annotations

import numpy as np

THRESHOLD = 0.5
#: Codes of :func:`outcomes`.
TN, TP, FP, FN = 0, 1, 2, 3


def outcomes(target: np.ndarray, prob: np.ndarray, threshold: float = THRESHOLD) -> np.ndarray:
    """Per step: ``TP``, ``FP``, ``FN`` or ``TN`` of the detection ``prob > threshold`` against ``target``."""
    truth = np.asarray(target).astype(bool)
    fired = np.asarray(prob) > threshold
    out = np.full(truth.shape, TN, dtype=np.int64)
    out[truth & fired] = TP
    out[~truth & fired] = FP
    out[truth & ~fired] = FN
    return out


def loop_closure_scores(target: np.ndarray, prob: np.ndarray, threshold: float = THRESHOLD) -> dict:
    """``loop_closure_precision``, ``_recall``, ``_f1``, the counts, and ``loop_closure_reason`` for any None."""
    codes = outcomes(target, prob, threshold)
    tp, fp, fn = (int((codes == c).sum()) for c in (TP, FP, FN))
    reasons = []
    precision = tp / (tp + fp) if tp + fp else None
    if precision is None:
        reasons.append("precision undefined: the detector never fired")
    recall = tp / (tp + fn) if tp + fn else None
    if recall is None:
        reasons.append("recall undefined: no loop closure in the test episodes")
    f1 = 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else None
    if f1 is None:
        reasons.append("F1 undefined: no positive label and no detection")
    return {
        "loop_closure_precision": precision,
        "loop_closure_recall": recall,
        "loop_closure_f1": f1,
        "loop_closure_tp": tp,
        "loop_closure_fp": fp,
        "loop_closure_fn": fn,
        "loop_closure_steps": int(codes.size),
        "loop_closure_threshold": threshold,
        "loop_closure_reason": "; ".join(reasons) or None,
        **ranking_scores(target, prob),
    }


def ranking_scores(target: np.ndarray, prob: np.ndarray) -> dict:
    """``loop_closure_positive_rate``, ``_average_precision`` and ``_roc_auc`` (None without both classes)."""
    from sklearn.metrics import average_precision_score, roc_auc_score

    truth = np.asarray(target).astype(bool).ravel()
    prob = np.asarray(prob, dtype=float).ravel()
    both = 0 < truth.sum() < truth.size
    return {
        "loop_closure_positive_rate": float(truth.mean()) if truth.size else None,
        "loop_closure_average_precision": float(average_precision_score(truth, prob)) if both else None,
        "loop_closure_roc_auc": float(roc_auc_score(truth, prob)) if both else None,
    }
