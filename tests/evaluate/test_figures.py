"""Every evaluation figure: a non-empty PNG of the size ``figure_size`` promises, drawn from the data."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from navrl.evaluate.figures import (
    DEPTH_SAMPLES,
    DPI,
    WIDTH_IN,
    decoder_steps,
    figure_size,
    save_depth,
    save_figures,
    save_loop_closure,
    save_position_maps,
    save_trajectories,
    save_value,
)
from navrl.envs.registry import resolve_layout
from navrl.evaluate.position_decoding import PositionDecoder
from navrl.evaluate.tsne import embed_cells, save_tsne, tsne_skip_reason


def _png(path) -> np.ndarray:
    with Image.open(path) as im:
        assert im.format == "PNG"
        return np.asarray(im.convert("RGB"))


def _assert_figure(path, size_in: tuple[float, float]) -> np.ndarray:
    img = _png(path)
    assert img.shape[:2] == (round(size_in[1] * DPI), round(size_in[0] * DPI))
    assert img.std() > 10 and len(np.unique(img.reshape(-1, 3), axis=0)) > 20  # drawn on, not blank
    return img


@pytest.fixture
def episodes(tiny_layout, episode_factory, tiny_walks):
    out = []
    for k, walk in enumerate(tiny_walks):
        walk = np.concatenate([walk] * 12)[:330]
        loops = (np.arange(len(walk)) % 7 == 0).astype(np.int64)
        out.append(episode_factory(tiny_layout, walk, goal_steps=[12 + k, 120, 250], seed=k, loop_closure=loops))
    return out


def test_trajectories_value_depth_and_loop_closure_figures(tmp_path, tiny_layout, episodes) -> None:
    e = episodes[0]
    _assert_figure(save_trajectories(tmp_path / "t.png", tiny_layout, episodes, title="t"),
                   figure_size("trajectories", tiny_layout, n_panels=4))
    _assert_figure(save_value(tmp_path / "v.png", tiny_layout, e, title="v"), figure_size("value", tiny_layout))
    _assert_figure(save_depth(tmp_path / "d.png", tiny_layout, e, title="d"),
                   figure_size("depth", tiny_layout, n_panels=DEPTH_SAMPLES, n_rows=2))
    _assert_figure(save_loop_closure(tmp_path / "l.png", tiny_layout, e, title="l"),
                   figure_size("loop_closure", tiny_layout))


def test_value_figure_shows_the_episode_it_is_given(tmp_path, tiny_layout, episodes) -> None:
    a = _png(save_value(tmp_path / "a.png", tiny_layout, episodes[0], title="same"))
    b = _png(save_value(tmp_path / "b.png", tiny_layout, episodes[1], title="same"))
    assert a.shape == b.shape and (a != b).any(-1).sum() > 50  # other goal steps, other red lines
    red = (a[..., 0] > 200) & (a[..., 1] < 60) & (a[..., 2] < 60)
    assert red.sum() > 100  # the goal events


def test_position_maps_paint_the_decoders_belief(tmp_path, tiny_layout, episodes) -> None:
    n_classes = int(np.prod(tiny_layout.position_grid))
    x = np.concatenate([np.eye(n_classes)[e.position_classes] for e in episodes])
    y = np.concatenate([e.position_classes for e in episodes])
    decoder = PositionDecoder(n_classes).fit(x, y)
    e = episodes[0]
    e.hidden = np.eye(n_classes)[e.position_classes]
    path = save_position_maps(tmp_path / "p.png", tiny_layout, e, decoder, labels="grid", title="p")
    _assert_figure(path, figure_size("position_decoding", tiny_layout, n_panels=len(decoder_steps(len(e)))))


def test_figures_of_a_cell_layout_have_its_aspect_and_outline_the_goal_cell(tmp_path, episode_factory) -> None:
    layout = resolve_layout("static_small")[0]  # 5 x 10 cells of 11 x 21 characters
    walk = np.array([layout.to_world(1, c) for c in range(1, 8)] * 8, dtype=np.float32)  # along the top row of cells
    e = episode_factory(layout, walk, goal_square=(1, 5), goal_steps=[8])  # the goal in cell (0, 2)
    assert figure_size("trajectories", layout) == (WIDTH_IN, round(WIDTH_IN * 5 / 10 + 0.9, 2))
    img = _assert_figure(save_trajectories(tmp_path / "t.png", layout, [e], title="t"),
                         figure_size("trajectories", layout))
    e.goal_cell = -1  # the same figure without the goal's outline (cue 1 is red too)
    plain = _png(save_trajectories(tmp_path / "plain.png", layout, [e], title="t"))
    rows, cols = np.nonzero(((img[..., 0] > 200) & (img[..., 1] < 60) & (img[..., 2] < 60)) & (img != plain).any(-1))
    # The outline is one cell: a square a tenth of the maze's width on the figure.
    assert 0.8 < np.ptp(rows) / np.ptp(cols) < 1.25 and np.ptp(cols) < img.shape[1] / 9
    n_classes = int(np.prod(layout.position_grid))
    e.hidden = np.eye(n_classes)[e.position_classes]
    decoder = PositionDecoder(n_classes).fit(e.hidden, e.position_classes)
    _assert_figure(save_position_maps(tmp_path / "p.png", layout, e, decoder, labels="grid", title="p"),
                   figure_size("position_decoding", layout, n_panels=len(decoder_steps(len(e)))))


def test_decoder_steps_start_at_zero_and_spread_out() -> None:
    assert decoder_steps(101).tolist() == [0, 4, 35, 75]
    assert decoder_steps(2).tolist() == [0, 1]


def test_save_figures_writes_what_the_agent_allows_and_says_why_not_the_rest(tmp_path, tiny_layout,
                                                                             episodes) -> None:
    files, skipped = save_figures(tmp_path, tiny_layout, episodes, showcase=2, test=[2, 3], decoder=None,
                                  labels="grid", agent_name="nav_a3c_d2", maze="tiny", tsne_points=100, seed=0)
    assert sorted(p.name for p in files) == ["depth.png", "loop_closure.png", "trajectories.png", "value.png"]
    assert set(skipped) == {"position_decoding.png", "tsne.png"} and "single goal" in skipped["tsne.png"]
    for e in episodes:
        e.depth_pred, e.loop_prob = {}, None
    _, skipped = save_figures(tmp_path, tiny_layout, episodes, showcase=2, test=[2, 3], decoder=None,
                              labels="grid", agent_name="nav_a3c", maze="tiny", tsne_points=100, seed=0)
    assert "no depth head" in skipped["depth.png"] and "no loop-closure head" in skipped["loop_closure.png"]
    assert not list(tmp_path.glob(".*tmp"))  # atomic writes leave no temporaries


def _corridor_walk(layout) -> np.ndarray:
    """World centres of the I-maze's central corridor (the row of its spawns), west to east."""
    row = layout.spawns[0][0]
    return np.array([layout.to_world(row, c) for c in range(layout.shape[1]) if not layout.walls[row, c]],
                    dtype=np.float32)


def test_tsne_separates_cell_states_by_goal_on_the_i_maze(tmp_path, i_maze_layout, episode_factory) -> None:
    rng = np.random.default_rng(0)
    goals = i_maze_layout.goal_candidates
    assert len(goals) == 4
    walk = np.concatenate([_corridor_walk(i_maze_layout)] * 4)
    centres = rng.normal(scale=4.0, size=(4, 16))
    episodes = []
    for k in range(8):
        g = k % 4
        e = episode_factory(i_maze_layout, walk, goal_square=goals[g], seed=k, rng=rng)
        e.cell_state = (centres[g] + 0.3 * rng.normal(size=(len(walk), 16))).astype(np.float32)
        episodes.append(e)
    assert tsne_skip_reason(i_maze_layout, episodes) is None
    xy, labels = embed_cells(episodes, points=240, seed=0)
    assert xy.shape == (240, 2) and len(set(labels.tolist())) == 4
    d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
    np.fill_diagonal(d, np.inf)
    assert (labels[d.argmin(1)] == labels).mean() > 0.95  # nearest neighbour shares the goal
    _assert_figure(save_tsne(tmp_path / "tsne.png", i_maze_layout, episodes, points=240, seed=0, title="t"),
                   figure_size("tsne", i_maze_layout))


def test_tsne_skip_reasons(i_maze_layout, tiny_layout, episode_factory) -> None:
    walk = _corridor_walk(i_maze_layout)
    same_goal = [episode_factory(i_maze_layout, walk, seed=k) for k in range(3)]
    assert "same goal" in tsne_skip_reason(i_maze_layout, same_goal)
    same_goal[0].cell_state = None
    assert "no LSTM" in tsne_skip_reason(i_maze_layout, same_goal)
    assert "single goal location" in tsne_skip_reason(tiny_layout, same_goal)
    assert "single goal location" in tsne_skip_reason(i_maze_layout, same_goal, random_goal=False)  # static
