"""Position decoding (paper, section 5, "Position decoding"; Table 1 "Position Acc").

"A linear classifier with multinomial probability distribution over the discretized
maze locations", trained on the agent's frozen representation — h_t of the top LSTM,
f_t for FF A3C — with no gradient into the agent. Here: scikit-learn's
``LogisticRegression`` (lbfgs, multinomial softmax, L2 with C = 1) on standardised
activations, fit on the steps of some test episodes and scored on the steps of the
others. Chance is the accuracy of always answering the training set's most common
class.
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass
class DecoderResult:
    """Accuracy on the held-out steps, beside chance (the majority class of the training steps)."""

    accuracy: float | None
    chance: float | None
    n_train: int
    n_test: int
    n_classes: int  # classes of the discretisation
    n_seen: int  # classes that occur in the training steps
    reason: str | None = None  # why accuracy is None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


class PositionDecoder:
    """Standardise, then multinomial logistic regression over ``n_classes`` locations.

    Args:
        n_classes: locations of the discretisation; :meth:`predict_proba` returns one
            column per location, zero for those never seen in training.
        c: inverse L2 strength of the logistic regression.
        max_iter: lbfgs iterations.
    """

    def __init__(self, n_classes: int, *, c: float = 1.0, max_iter: int = 1000) -> None:
        from sklearn.linear_model import LogisticRegression
        from sklearn.pipeline import make_pipeline
        from sklearn.preprocessing import StandardScaler

        self.n_classes = n_classes
        self.model = make_pipeline(StandardScaler(), LogisticRegression(C=c, max_iter=max_iter))

    def fit(self, x: np.ndarray, y: np.ndarray) -> PositionDecoder:
        from threadpoolctl import threadpool_limits

        # Matrices of a few thousand x 256: BLAS threads cost more than they give,
        # several times more on busy cores (1.7 s vs 4.8 s for 3,000 steps on 2 cores).
        with threadpool_limits(limits=1, user_api="blas"):
            self.model.fit(np.asarray(x, dtype=np.float64), np.asarray(y))
        return self

    @property
    def classes(self) -> np.ndarray:
        return self.model.classes_

    def predict_proba(self, x: np.ndarray) -> np.ndarray:
        """``(N, n_classes)`` probabilities over every location."""
        out = np.zeros((len(x), self.n_classes))
        out[:, self.classes] = self.model.predict_proba(np.asarray(x, dtype=np.float64))
        return out

    def predict(self, x: np.ndarray) -> np.ndarray:
        return self.model.predict(np.asarray(x, dtype=np.float64))


def decode_positions(train_x: np.ndarray, train_y: np.ndarray, test_x: np.ndarray, test_y: np.ndarray, *,
                     n_classes: int) -> tuple[DecoderResult, PositionDecoder | None]:
    """Fit a :class:`PositionDecoder` on the training steps and score it on the test steps.

    Returns:
        the result, and the fitted decoder (None when it could not be fit: fewer than
        two classes among the training steps, or no step on either side).
    """
    train_y, test_y = np.asarray(train_y), np.asarray(test_y)
    seen = np.unique(train_y)
    base = dict(n_train=len(train_y), n_test=len(test_y), n_classes=n_classes, n_seen=len(seen))
    if len(train_y) == 0 or len(test_y) == 0:
        return DecoderResult(None, None, **base, reason="no steps to train or to test on"), None
    values, counts = np.unique(train_y, return_counts=True)
    chance = float((test_y == values[counts.argmax()]).mean())
    if len(seen) < 2:
        return DecoderResult(None, chance, **base, reason="the training steps visit a single location"), None
    decoder = PositionDecoder(n_classes).fit(train_x, train_y)
    accuracy = float((decoder.predict(test_x) == test_y).mean())
    return DecoderResult(accuracy, chance, **base), decoder


def split_episodes(n: int, train_fraction: float) -> tuple[list[int], list[int]]:
    """Indices of the training episodes (the first ``round(n * train_fraction)``, at least one) and the rest."""
    if not 0 < train_fraction < 1:
        raise ValueError(f"decoder_train_fraction must be in (0, 1), got {train_fraction!r}")
    k = min(max(1, round(n * train_fraction)), n - 1) if n > 1 else n
    return list(range(k)), list(range(k, n))


def position_label(layout, x: float, y: float, labels: str = "grid") -> int:
    """Class of world point ``(x, y)``: its position-grid index (``"grid"``) or square index (``"squares"``)."""
    if labels == "grid":
        return layout.position_class(x, y)
    return layout.cell_index(*layout.to_square(x, y))


def label_raster(layout, px: int, labels: str = "grid") -> np.ndarray:
    """Class of every pixel of a top-down map of the world at ``px`` pixels per cell, row 0 at the top.

    The raster is ``navrl.view.maps.map_raster``'s (``raster_shape``); indexing a
    decoder's probabilities with it paints its belief on the map.
    """
    from navrl.view.maps import pixel_centres

    xs, ys = pixel_centres(layout, px)
    # Both labellings are row-major indices over a grid of rows and columns, so a
    # pixel's class is its row's class plus its column's (less their shared corner).
    col = np.array([position_label(layout, x, ys[0], labels) for x in xs], dtype=np.int64)
    row = np.array([position_label(layout, xs[0], y, labels) for y in ys], dtype=np.int64)
    return row[:, None] + (col - col[0])[None, :]
