"""The evaluation video: first-person view beside the map with trail and belief, over the value trace."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

import navrl
from navrl.evaluate.position_decoding import PositionDecoder
from navrl.evaluate.video import HEADER_PX, EvalVideoFrames, save_eval_video
from navrl.view.maps import GOAL_RGB, floor_rect, map_pixel


@pytest.fixture
def env():
    env = navrl.make_env("tiny", seed=0, width=32, height=32)
    yield env
    env.close()


@pytest.fixture
def episode(env, episode_factory, tiny_walks):
    walk = np.concatenate(tiny_walks[:2])
    e = episode_factory(env.layout, walk, goal_steps=[10])
    e.frames = np.random.default_rng(0).integers(0, 256, (len(e), 32, 32, 3), dtype=np.uint8)
    e.fruit_states = [[] for _ in range(len(e))]
    return e


def test_frames_hold_the_view_the_map_and_change_with_the_step(env, episode) -> None:
    frames = EvalVideoFrames(env, episode, title="test")
    first, later = frames.frame(0), frames.frame(20)
    assert first.shape == (*frames.size, 3) and frames.size[0] % 16 == 0 and frames.size[1] % 16 == 0
    view = first[HEADER_PX : HEADER_PX + frames.view_h, : frames.view_w]
    scaled = np.repeat(np.repeat(episode.frames[0], frames.scale, 0), frames.scale, 1)
    assert np.array_equal(view, scaled)  # the first-person view, upscaled, pixel for pixel
    assert (first != later).any(-1).sum() > 500


def test_belief_is_painted_where_the_decoder_puts_the_agent(env, episode) -> None:
    layout = env.layout
    n_classes = int(np.prod(layout.position_grid))
    x = np.eye(n_classes)[episode.position_classes] * 3
    episode.hidden = x
    decoder = PositionDecoder(n_classes).fit(x, episode.position_classes)
    plain = EvalVideoFrames(env, episode).frame(5)
    painted = EvalVideoFrames(env, episode, decoder=decoder).frame(5)
    frames = EvalVideoFrames(env, episode, decoder=decoder)
    # A corner of the agent's square, away from its marker, takes the belief's colour.
    x0, _, _, y1 = floor_rect(layout, *layout.to_square(*episode.positions[5]))
    u, v = map_pixel(layout, frames.px, x0, y1)
    row, col = HEADER_PX + int(v) + 1, frames.view_w + 8 + int(u) + 1
    assert (plain[row, col].astype(int) - painted[row, col].astype(int)).any()


def test_saved_video_has_one_frame_per_step_at_real_time(tmp_path, env, episode) -> None:
    path = save_eval_video(tmp_path / "episode.mp4", env, episode, title="t", fps=15)
    assert path.stat().st_size > 1000 and not list(tmp_path.glob(".*tmp*"))
    reader = imageio.get_reader(path)
    meta = reader.get_meta_data()
    n = sum(1 for _ in reader)
    reader.close()
    assert n == len(episode) and meta["fps"] == 15


def test_an_episode_without_frames_is_refused(env, episode) -> None:
    episode.frames = None
    with pytest.raises(ValueError, match="frames=True"):
        EvalVideoFrames(env, episode)


def test_the_map_of_a_cell_layout_spans_its_world_with_the_goal_in_its_cell(episode_factory) -> None:
    env = navrl.make_env("static_small", seed=0, width=32, height=32)  # 5 x 10 cells
    layout = env.layout
    walk = np.array([layout.to_world(1, c) for c in range(1, 8)] * 3, dtype=np.float32)  # along the top row of cells
    e = episode_factory(layout, walk)
    e.frames = np.zeros((len(e), 32, 32, 3), dtype=np.uint8)
    e.fruit_states = [[] for _ in range(len(e))]
    n_classes = int(np.prod(layout.position_grid))
    e.hidden = np.eye(n_classes)[e.position_classes] * 3
    decoder = PositionDecoder(n_classes).fit(e.hidden, e.position_classes)
    frames = EvalVideoFrames(env, e, decoder=decoder)
    env.close()
    assert frames.background.shape[:2] == (5 * frames.px, 10 * frames.px) == frames.raster.shape
    frame = frames.frame(0)
    u, v = map_pixel(layout, frames.px, *layout.to_world(*divmod(e.goal_cell, layout.shape[1])))
    assert tuple(frame[HEADER_PX + int(v), frames.view_w + 8 + int(u)]) == tuple(round(255 * c) for c in GOAL_RGB)
