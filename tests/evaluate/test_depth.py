"""Depth accuracy of classification and [MSE] heads against known predictions."""

from __future__ import annotations

import numpy as np
import pytest

from navrl.envs.labels import depth_classes
from navrl.evaluate.depth import depth_scores, predicted_classes


def _targets(n: int = 50) -> tuple[np.ndarray, np.ndarray]:
    depth = np.random.default_rng(0).uniform(0.0, 0.5, size=(n, 4, 16))
    return depth, depth_classes(depth)


def test_exact_class_probabilities_score_one_and_a_shift_scores_zero() -> None:
    depth, classes = _targets()
    exact = np.eye(8)[classes] * 0.9 + 0.1 / 8
    assert depth_scores(exact, classes, depth)["accuracy"] == 1.0
    shifted = np.eye(8)[(classes + 1) % 8]
    out = depth_scores(shifted, classes, depth)
    assert out["accuracy"] == 0.0 and out["kind"] == "classification" and "rmse" not in out


def test_regression_head_is_banded_with_the_env_edges_and_has_an_rmse() -> None:
    depth, classes = _targets()
    out = depth_scores(depth, classes, depth)
    assert out["accuracy"] == 1.0 and out["rmse"] == pytest.approx(0.0) and out["kind"] == "regression"
    out = depth_scores(depth + 0.1, classes, depth)
    assert out["rmse"] == pytest.approx(0.1) and out["accuracy"] < 0.9
    assert predicted_classes(np.array([[[-1.0, 2.0]]])).tolist() == [[[0, 7]]]  # clipped to [0, 1]


def test_chance_is_the_share_of_the_most_common_band() -> None:
    classes = np.array([0, 0, 0, 5]).reshape(1, 1, 4)
    out = depth_scores(np.eye(8)[classes], classes, np.zeros((1, 1, 4)))
    assert out["chance"] == 0.75
