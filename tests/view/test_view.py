"""``navrl-view``: the files it writes, their sizes, and its errors."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

import navrl
from navrl.cli.view import main
from navrl.envs.registry import maze_names, resolve_layout
from navrl.view.maps import (
    FLOOR_RGB,
    LEGEND_WIDTH_IN,
    MAP_DPI,
    MIN_WALL_PX,
    cue_rgb,
    floor_rect,
    map_figsize,
    map_pixel,
    map_raster,
    raster_shape,
    save_map,
    square_colours,
    wall_rgb,
)
from navrl.view.tour import STRIP_DPI, STRIP_PANEL_IN, run_tour, strip_figsize, strip_indices, video_frame_size

STEPS = 12


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("view")
    main(["tiny", "--out", str(out), "--steps", str(STEPS), "--width", "32", "--height", "32", "--tour", "random"])
    return out


def _png_size(path) -> tuple[int, int]:
    img = imageio.imread(path)
    return img.shape[0], img.shape[1]


def test_writes_map_strip_and_video(written, capsys):
    for name in ("map.png", "strip.png", "tour.mp4"):
        assert (written / name).stat().st_size > 1000, name


def test_map_and_strip_sizes(written):
    env = navrl.make_env("tiny", width=32, height=32)
    w_in, h_in = map_figsize(env.layout)
    assert _png_size(written / "map.png") == (round(h_in * MAP_DPI), round(w_in * MAP_DPI))
    n = len(strip_indices(STEPS + 1, 8))
    assert n == 8
    w_in, h_in = strip_figsize(n, 0.5, panel_in=2 * STRIP_PANEL_IN)  # each frame beside its depth image
    assert _png_size(written / "strip.png") == (round(h_in * STRIP_DPI), round(w_in * STRIP_DPI))


def test_video_has_one_frame_per_observation(written):
    env = navrl.make_env("tiny", seed=0, width=32, height=32)
    tour = run_tour(env, STEPS, "random", seed=0)
    assert len(tour) == STEPS + 1
    with imageio.get_reader(written / "tour.mp4") as reader:
        assert reader.count_frames() == STEPS + 1
        first = reader.get_data(0)
    assert first.shape[:2] == video_frame_size(env, tour)
    assert first.shape[0] % 16 == 0 and first.shape[1] % 16 == 0


def test_gif_and_stdout(tmp_path, capsys):
    main(["tiny", "--out", str(tmp_path), "--steps", "5", "--width", "16", "--height", "16", "--format", "gif"])
    with imageio.get_reader(tmp_path / "tour.gif") as reader:
        assert sum(1 for _ in reader) == 6
    assert str(tmp_path / "tour.gif") in capsys.readouterr().out


def test_bad_maze_name_lists_valid_names(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["no_such_maze", "--out", str(tmp_path)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "no_such_maze" in err
    for name in maze_names():
        assert name in err


def test_tour_breaks_at_episode_end():
    env = navrl.make_env("tiny", seed=1, width=16, height=16, episode_steps=20)  # 5 agent steps
    tour = run_tour(env, 12, "random", seed=1)
    assert tour.breaks[[0, 5, 10]].all()
    np.testing.assert_array_equal(tour.actions[0], -1)


def test_map_colours_walls_by_region():
    layout = navrl.make_env("static_small", width=16, height=16).layout
    colours = square_colours(layout)
    r, c = 0, 0  # the north-west corner wall, region A
    np.testing.assert_allclose(colours[r, c], wall_rgb(int(layout.regions[r, c])))
    # Floor and wall differ: a person can tell corridors from walls.
    assert not np.allclose(colours[1, 1], colours[0, 0])


def test_map_raster_spans_the_world_with_visible_thin_walls():
    layout = resolve_layout("static_small")[0]  # 5 x 10 cells, walls 0.02 cells thin
    px = 8
    raster = map_raster(layout, px)
    assert raster.shape == (*raster_shape(layout, px), 3) == (5 * px, 10 * px, 3) and raster.dtype == np.uint8
    floor = (np.asarray(FLOOR_RGB) * 255).round()
    # Row 1, column 8 is the wall between cells 3 and 4 of the top row: the line x = 4, y in 4..5.
    wall = (wall_rgb(int(layout.regions[1, 8])) * 255).round()
    band = raster[px // 2, 4 * px - 3 : 4 * px + 3].astype(float)
    assert (np.abs(band - wall).max(-1) < 2).sum() >= MIN_WALL_PX  # drawn at least MIN_WALL_PX thick
    np.testing.assert_allclose(raster[px // 2, 4 * px - 3], floor, atol=1)  # the cells either side are floor
    np.testing.assert_allclose(raster[px // 2, 4 * px + 2], floor, atol=1)
    # Row 2, column 3 is cue wall 1, along the line y = 4 under cell (0, 1).
    assert (layout.walls[2, 3], layout.rows[2][3]) == (True, "1")
    column = raster[px - 3 : px + 3, px + px // 2].astype(float)
    assert (np.abs(column - np.asarray(cue_rgb(1)) * 255).max(-1) < 2).sum() >= MIN_WALL_PX
    # A pixel's world point: the top-left cell's centre is floor, at pixel (px / 2, px / 2).
    assert map_pixel(layout, px, *layout.to_world(1, 1)) == (px / 2, px / 2)
    np.testing.assert_allclose(raster[px // 2, px // 2], floor, atol=1)


def test_floor_rect_is_the_cell_or_a_box_on_an_opening():
    layout = resolve_layout("static_small")[0]
    assert floor_rect(layout, 1, 1) == (0.0, 1.0, 4.0, 5.0)  # the top-left cell
    x0, x1, y0, y1 = floor_rect(layout, 2, 7)  # the opening below cell (0, 3): on the line y = 4
    assert (x0, x1) == (3.0, 4.0) and y0 < 4.0 < y1 and y1 - y0 == pytest.approx(0.3)


def test_map_figure_has_the_worlds_aspect(tmp_path):
    layout = resolve_layout("static_small")[0]
    w_in, h_in = map_figsize(layout)
    assert w_in == pytest.approx(8.0 + LEGEND_WIDTH_IN) and h_in == pytest.approx(4.0 + 1.4)  # 10 x 5 cells
    assert _png_size(save_map(tmp_path / "m.png", layout)) == (round(h_in * MAP_DPI), round(w_in * MAP_DPI))
