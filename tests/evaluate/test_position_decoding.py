"""The linear position decoder: separable activations decode perfectly, shuffled labels at chance."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from navrl.envs.registry import resolve_layout
from navrl.evaluate.position_decoding import PositionDecoder, decode_positions, label_raster, split_episodes
from navrl.evaluate.run import position_decoding
from navrl.view.maps import pixel_centres, raster_shape


def _separable(n: int, n_classes: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    y = rng.integers(0, n_classes, n)
    x = 3.0 * np.eye(n_classes)[y] + 0.3 * rng.normal(size=(n, n_classes))
    return np.concatenate([x, rng.normal(size=(n, 8))], axis=1), y  # plus uninformative units


def test_separable_activations_decode_with_accuracy_one() -> None:
    rng = np.random.default_rng(0)
    (xa, ya), (xb, yb) = _separable(600, 6, rng), _separable(400, 6, rng)
    result, decoder = decode_positions(xa, ya, xb, yb, n_classes=10)
    assert result.accuracy == 1.0 and result.n_seen == 6 and result.n_classes == 10
    assert result.chance == pytest.approx(np.mean(yb == np.bincount(ya).argmax()))
    probs = decoder.predict_proba(xb)
    assert probs.shape == (400, 10) and np.allclose(probs.sum(1), 1.0)
    assert (probs[:, 6:] == 0).all()  # locations never seen in training get no probability


def test_shuffled_labels_decode_at_about_chance() -> None:
    rng = np.random.default_rng(1)
    x, y = _separable(4000, 5, rng)
    y_shuffled = rng.permutation(y)
    result, _ = decode_positions(x[:2000], y_shuffled[:2000], x[2000:], y_shuffled[2000:], n_classes=5)
    assert result.chance == pytest.approx(0.2, abs=0.03)
    assert abs(result.accuracy - result.chance) < 0.04


def test_a_decoder_needs_two_locations_and_steps_on_both_sides() -> None:
    x = np.zeros((10, 3))
    one, decoder = decode_positions(x, np.zeros(10, int), x, np.zeros(10, int), n_classes=4)
    assert one.accuracy is None and decoder is None and "single location" in one.reason and one.chance == 1.0
    empty, _ = decode_positions(x, np.arange(10) % 2, x[:0], np.zeros(0, int), n_classes=4)
    assert empty.accuracy is None and "no steps" in empty.reason


def test_split_episodes_holds_out_the_last_ones() -> None:
    assert split_episodes(10, 0.5) == ([0, 1, 2, 3, 4], [5, 6, 7, 8, 9])
    assert split_episodes(3, 0.9) == ([0, 1], [2])  # at least one test episode
    assert split_episodes(1, 0.5) == ([0], [])
    with pytest.raises(ValueError, match="decoder_train_fraction"):
        split_episodes(4, 1.0)


def test_episodes_whose_state_encodes_the_position_class_decode_perfectly(tiny_layout, episode_factory,
                                                                         tiny_walks) -> None:
    # A 5 x 5 position grid, coarser than tiny's 11 x 11 squares (its own grid is one class a square).
    layout = dataclasses.replace(tiny_layout, position_grid=(5, 5))
    n_classes = int(np.prod(layout.position_grid))
    episodes = []
    for k, walk in enumerate(tiny_walks * 2):
        classes = np.array([layout.position_class(x, y) for x, y in walk])
        hidden = np.eye(n_classes)[classes] * 2.0 + 0.1 * np.random.default_rng(k).normal(size=(len(walk), n_classes))
        episodes.append(episode_factory(layout, walk, hidden=hidden.astype(np.float32), seed=k))
    result, decoder = position_decoding(episodes, [0, 1, 2, 3], [4, 5, 6, 7], "grid", n_classes)
    assert result.accuracy == 1.0 and isinstance(decoder, PositionDecoder)
    # Against square labels the same states are coarser than the classes: below 1, above chance.
    squares, _ = position_decoding(episodes, [0, 1, 2, 3], [4, 5, 6, 7], "squares", 121)
    assert squares.chance < squares.accuracy < 1.0


def test_label_raster_paints_each_square_with_its_class(tiny_layout) -> None:
    n_rows, n_cols = tiny_layout.shape  # squares of 1 cell
    grid = label_raster(tiny_layout, 1, "grid")
    squares = label_raster(tiny_layout, 3, "squares")
    assert grid.shape == (n_rows, n_cols) and squares.shape == (3 * n_rows, 3 * n_cols)
    for r, c in [(0, 0), (5, 5), (1, 5), (10, 3)]:
        assert grid[r, c] == tiny_layout.position_class(*tiny_layout.to_world(r, c))
        assert (squares[3 * r : 3 * r + 3, 3 * c : 3 * c + 3] == r * n_cols + c).all()


def test_label_raster_of_a_cell_layout_spans_the_world_like_the_map() -> None:
    layout = resolve_layout("static_small")[0]  # 5 x 10 cells of 11 x 21 characters
    px = 4
    grid = label_raster(layout, px, "grid")
    squares = label_raster(layout, px, "squares")
    assert grid.shape == squares.shape == raster_shape(layout, px) == (5 * px, 10 * px)
    g_cols = layout.position_grid[1]
    for row, col in [(0, 0), (2, 7), (4, 9)]:  # cells: one grid class each, and their odd character
        block = (slice(row * px, (row + 1) * px), slice(col * px, (col + 1) * px))
        assert (grid[block] == row * g_cols + col).all()
        assert (squares[block] == layout.cell_index(2 * row + 1, 2 * col + 1)).all()
    xs, ys = pixel_centres(layout, px)
    for i, j in [(0, 0), (7, 30), (19, 39)]:
        assert grid[i, j] == layout.position_class(xs[j], ys[i])
        assert squares[i, j] == layout.cell_index(*layout.to_square(xs[j], ys[i]))
