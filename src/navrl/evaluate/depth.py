"""Depth prediction scores of the D1 / D2 heads (paper, section 3.1 and Figure 6 left).

Classification heads (64 independent 8-way softmaxes): accuracy of the most likely
band against the band label, over every pixel of every test step. Regression
("[MSE]") heads: the predicted depth is quantised with the same band edges
(``navrl.envs.labels.depth_classes``) for the accuracy, and the RMSE of the depth
itself is reported too. Chance is the accuracy of always answering the most common
band of the test steps.
"""

from __future__ import annotations

import numpy as np

from navrl.envs.labels import depth_classes


def predicted_classes(pred: np.ndarray) -> np.ndarray:
    """``(T, rows, cols)`` bands from probabilities ``(T, rows, cols, K)`` or depths ``(T, rows, cols)``."""
    pred = np.asarray(pred)
    return pred.argmax(-1) if pred.ndim == 4 else depth_classes(np.clip(pred, 0.0, 1.0))


def depth_scores(pred: np.ndarray, target_class: np.ndarray, target_depth: np.ndarray) -> dict:
    """``accuracy``, ``chance`` and, for a regression head, ``rmse`` (in units of the far range)."""
    target_class = np.asarray(target_class)
    accuracy = float((predicted_classes(pred) == target_class).mean())
    counts = np.bincount(target_class.ravel())
    out = {"accuracy": accuracy, "chance": float(counts.max() / counts.sum()),
           "kind": "classification" if np.ndim(pred) == 4 else "regression"}
    if np.ndim(pred) == 3:
        out["rmse"] = float(np.sqrt(np.mean((np.asarray(pred) - np.asarray(target_depth)) ** 2)))
    return out
