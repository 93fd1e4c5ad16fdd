"""``navrl-view``: the files it writes, their sizes, and its errors."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

import navrl
from navrl.cli.view import main
from navrl.envs.registry import maze_names
from navrl.view.maps import MAP_DPI, map_figsize, map_raster, square_colours, wall_rgb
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
    raster = map_raster(layout, 5)
    assert raster.shape == (layout.shape[0] * 5, layout.shape[1] * 5, 3) and raster.dtype == np.uint8
    # Floor and wall differ: a person can tell corridors from walls.
    assert not np.allclose(colours[1, 1], colours[0, 0])
