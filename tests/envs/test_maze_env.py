"""MazeEnv behaviour: specs, determinism, rewards, respawn, truncation, labels, physics."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
import torch
from tensordict import TensorDict
from torchrl.envs import ParallelEnv, SerialEnv
from torchrl.envs.utils import check_env_specs

import navrl
from navrl import keys
from navrl.envs import MazeConfig, MazeEnv, maze_names, parse_layout
from navrl.envs.actions import ACTION_NAMES
from navrl.envs.labels import DEPTH_EDGES, LoopClosureLabeler, depth_classes, depth_ray_directions
from navrl.envs.mjcf import AGENT_RADIUS, EYE_HEIGHT, FLOOR_GROUP, WALL_GROUP

SMALL = {"width": 16, "height": 16}
FORWARD = ACTION_NAMES.index("forward")
LOOK_LEFT = ACTION_NAMES.index("look_left")


def corridor(row: str, *, extra_meta: str = "") -> MazeEnv:
    """A one-square-wide east-west corridor of 1-cell squares; the agent starts facing east."""
    text = f"@square_size 1\n{extra_meta}\n{'#' * len(row)}\n{row}\n{'#' * len(row)}\n"
    env = MazeEnv(parse_layout(text), MazeConfig(**SMALL), seed=0)
    env.reset()
    face_east(env)
    return env


def face_east(env: MazeEnv) -> None:
    env.data.qpos[2] = 0.0
    env.data.qvel[2] = 0.0
    mujoco.mj_forward(env.model, env.data)


def step(env: MazeEnv, action: int) -> TensorDict:
    return env.step(TensorDict({keys.ACTION: torch.tensor(action)}, batch_size=()))["next"]


def drive(env: MazeEnv, action: int, n: int) -> list[TensorDict]:
    return [step(env, action) for _ in range(n)]


@pytest.mark.parametrize("maze", [m for m in maze_names() if m != "procedural"])
def test_specs_every_maze(maze):
    env = navrl.make_env(maze, seed=0, **SMALL)
    check_env_specs(env, seed=0)
    env.close()


def test_specs_procedural_and_other_sizes():
    check_env_specs(navrl.make_env("procedural", size=(3, 4), layout_seed=2, seed=0, **SMALL))
    env = navrl.make_env("tiny", seed=0, width=24, height=20, depth_shape=(2, 8), action_repeat=2)
    check_env_specs(env)
    td = env.reset()
    assert td[keys.PIXELS].shape == (20, 24, 3)
    assert td[keys.DEPTH].shape == (2, 8) and td[keys.DEPTH_CLASS].shape == (2, 8)


def test_observation_keys_and_dtypes():
    env = navrl.make_env("tiny", seed=0, **SMALL)
    td = env.reset()
    assert td[keys.PIXELS].dtype == torch.uint8 and td[keys.PIXELS].shape == (16, 16, 3)
    assert td[keys.VELOCITY].shape == (6,) and td[keys.PREV_ACTION].shape == (8,)
    assert td[keys.PREV_ACTION].sum() == 0 and td[keys.PREV_REWARD].item() == 0
    assert bool(td[keys.RESPAWNED]) and td[keys.LOOP_CLOSURE].item() == 0
    assert td[keys.DEPTH].min() >= 0 and td[keys.DEPTH].max() <= 1
    nxt = step(env, 3)
    assert nxt[keys.PREV_ACTION].argmax().item() == 3 and nxt[keys.PREV_ACTION].sum() == 1


def test_depth_image_only_when_asked_and_planar_like_the_targets():
    assert keys.DEPTH_IMAGE not in navrl.make_env("tiny", seed=0, **SMALL).reset().keys()
    text = "#######\n#P....#\n#.###G#\n#######\n"  # the end wall 4.5 squares ahead; no prop in view
    env = MazeEnv(parse_layout(text), MazeConfig(width=32, height=32, depth_image=True), seed=0)
    env.reset()
    face_east(env)
    td = step(env, LOOK_LEFT)  # any action: look_left then face east again for an exact pose
    face_east(env)
    env._sense(out := env._arrays(1), 0, prev_action=None, reward=0.0, goal=False, respawned=False, fruit=False,
               reset_loops=False, truncated=False)
    image = out.depth_image[0, ..., 0]
    assert td[keys.DEPTH_IMAGE].shape == (32, 32, 1) and td[keys.DEPTH_IMAGE].dtype == torch.float32
    far = env.config.depth_far
    assert image[14:18, 14:18] == pytest.approx(np.full((4, 4), 4.5 / far), abs=2e-3)  # the end wall
    assert image[-1, 16] < image[16, 16]  # the floor below is nearer
    # The targets' rays sample the same depth: their centre columns on the end wall.
    assert out.depth[0, 1:3, 7:9] == pytest.approx(image[14:18, 14:18].mean(), abs=2e-3)
    check_env_specs(env)
    check_env_specs(navrl.make_env("tiny", num_envs=2, seed=0, depth_image=True, **SMALL))


def test_same_seed_same_rollout_other_seed_differs():
    def rollout(seed):
        env = navrl.make_env("static_small", seed=seed, **SMALL)
        torch.manual_seed(123)  # rollout's random actions
        return env.rollout(60, break_when_any_done=False)

    a, b, c = rollout(5), rollout(5), rollout(6)
    assert torch.equal(a[keys.PIXELS], b[keys.PIXELS])
    assert torch.equal(a["next", keys.REWARD], b["next", keys.REWARD])
    assert torch.equal(a["next", *keys.POSITION], b["next", *keys.POSITION])
    assert not torch.equal(a[keys.PIXELS], c[keys.PIXELS])


def test_reward_for_each_fruit_and_goal():
    env = corridor("#PASLG#")
    rewards = torch.cat([td[keys.REWARD] for td in drive(env, FORWARD, 40)])
    events = rewards[rewards != 0].tolist()
    assert events[:4] == [1.0, 2.0, -1.0, 10.0]  # apple, strawberry, lemon, goal in order
    assert [x for x, y, kind, alive in env.fruit_state() if alive] == []  # all eaten, none refilled


def test_goal_respawns_at_a_spawn_with_goal_fixed():
    env = corridor("#P...G#")
    goal_cell = env.layout.cell_index(1, 5)
    for td in drive(env, FORWARD, 60):
        if td[keys.GOAL_REACHED].item():
            break
    else:
        pytest.fail("goal never reached driving straight at it")
    assert td[keys.REWARD].item() == 10.0 and td[keys.RESPAWNED].item()
    assert td[keys.POSITION].tolist() == pytest.approx([1.5, 1.5])  # the only spawn square
    assert td[keys.VELOCITY].abs().max().item() == 0.0
    assert td[keys.GOAL_CELL].item() == goal_cell and env.goal_square == (1, 5)
    assert td[keys.LOOP_CLOSURE].item() == 0


def test_melon_respawns_and_refills():
    env = corridor("#PAM.#", extra_meta="@refill_on_respawn yes\n@respawn_when_cleared yes")
    rewards, respawns = [], []
    for _ in range(40):
        td = step(env, FORWARD)
        rewards.append(td[keys.REWARD].item())
        respawns.append(td[keys.RESPAWNED].item())
        face_east(env)
    assert [r for r in rewards if r][:4] == [1.0, 10.0, 1.0, 10.0]  # apple, melon, refilled apple, melon
    assert sum(respawns) >= 2


def test_cleared_arena_respawns_and_refills():
    env = corridor("#PAA.#", extra_meta="@respawn_when_cleared yes")
    got = []
    for _ in range(40):
        td = step(env, FORWARD)
        got.append((td[keys.REWARD].item(), td[keys.RESPAWNED].item()))
        face_east(env)
    assert got.count((1.0, False)) >= 1 and (1.0, True) in got  # second apple clears and respawns


def test_truncation_at_episode_length():
    env = navrl.make_env("tiny", seed=0, episode_steps=40, **SMALL)
    td = env.rollout(100, break_when_any_done=True)
    assert td.shape == (10,)  # 40 env steps / action repeat 4
    assert td["next", keys.TRUNCATED][-1].item() and not td["next", keys.TERMINATED].any()
    assert not td["next", keys.DONE][:-1].any()


def test_static_goal_fixed_random_goal_redrawn():
    static = navrl.make_env("static_small", seed=0, **SMALL)
    random = navrl.make_env("random_goal_small", seed=0, **SMALL)
    static_goals = {static.reset()[keys.GOAL_CELL].item() for _ in range(6)}
    random_goals = {random.reset()[keys.GOAL_CELL].item() for _ in range(12)}
    assert len(static_goals) == 1
    assert len(random_goals) >= 3
    cands = {random.layout.cell_index(r, c) for r, c in random.layout.goal_candidates}
    assert random_goals <= cands


def test_i_maze_goal_in_an_alcove_apples_on_the_corridor():
    env = navrl.make_env("i_maze", seed=0, **SMALL)
    layout = env.layout
    alcoves = set(layout.goal_candidates)
    assert len(alcoves) == 4
    corridor_row = {(r, c) for r, c, kind in layout.fruit}
    assert all(r == 5 for r, _ in corridor_row) and len(corridor_row) == 4
    goals = set()
    for _ in range(40):
        env.reset()
        goals.add(env.goal_square)
        squares = {layout.to_square(x, y) for x, y, _, alive in env.fruit_state() if alive}
        assert squares == corridor_row  # every apple where the layout puts it, none in an alcove
    assert goals == alcoves  # each alcove hides the goal in some episodes, one per episode


def test_random_goal_mazes_still_redraw_their_fruit():
    env = navrl.make_env("random_goal_small", seed=0, **SMALL)
    layout = env.layout
    placements = set()
    for _ in range(10):
        env.reset()
        squares = frozenset(layout.to_square(x, y) for x, y, *_ in env.fruit_state())
        assert env.goal_square not in squares and len(squares) == len(layout.fruit)
        placements.add(squares)
    assert len(placements) == 10 and frozenset((r, c) for r, c, _ in layout.fruit) not in placements


def test_velocity_in_agent_frame():
    env = corridor("#P......G#")
    td = drive(env, FORWARD, 5)[-1]
    forward, left, *_, yaw_rate = td[keys.VELOCITY].tolist()
    assert forward > 1.0 and abs(left) < 1e-3 and abs(yaw_rate) < 1e-6
    td = drive(env, LOOK_LEFT, 3)[-1]
    assert td[keys.VELOCITY][5].item() > 1.0  # turning left is a positive yaw rate


def test_depth_against_a_hand_placed_wall():
    env = corridor("#P...G#")  # agent at x = 1.5, end wall face at x = 6; props are not depth
    x, y, yaw = env.pose
    depth = env.depth_at(x, y, yaw)
    far = env.config.depth_far
    centre = depth[1:3, 7:9]  # middle rows, central columns see the end wall
    assert centre == pytest.approx(np.full((2, 2), 4.5 / far), abs=1e-6)
    # Bottom row: the floor at planar distance eye height / slope.
    slope = env.config.depth_band * 0.75
    assert depth[3, 7:9] == pytest.approx([0.5 / slope / far] * 2, abs=1e-6)
    # Classes follow the edges.
    expected = np.searchsorted(np.asarray(DEPTH_EDGES[1:-1]), 4.5 / far, side="right")
    assert (env.step(TensorDict({keys.ACTION: torch.tensor(LOOK_LEFT)}, []))["next", *keys.DEPTH_CLASS].shape
            == (4, 16))
    assert depth_classes(centre).tolist() == [[expected] * 2] * 2


@pytest.mark.parametrize("maze", ["static_small", "stairway_to_melon"])
def test_depth_equals_a_ray_per_cell_against_walls_and_floor(maze):
    """One horizontal ray per column gives the same depth as casting every cell's ray in 3D."""
    env = navrl.make_env(maze, seed=0, width=32, height=24)
    rays = depth_ray_directions(env.config.depth_shape, fovy_deg=env.config.fovy, aspect=32 / 24,
                                band=env.config.depth_band)
    groups = np.zeros(mujoco.mjNGROUP, dtype=np.uint8)
    groups[[WALL_GROUP, FLOOR_GROUP]] = 1
    dist, geom = np.zeros(len(rays)), np.zeros(len(rays), dtype=np.int32)
    rng = np.random.default_rng(0)
    env.reset()
    for r, c in [env.layout.floor[i] for i in rng.choice(len(env.layout.floor), 40)]:
        x, y = np.array(env.layout.to_world(r, c)) + rng.uniform(-0.2, 0.2, 2)
        yaw = rng.uniform(-np.pi, np.pi)
        rotation = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
        mujoco.mj_multiRay(env.model, env.data, np.array([x, y, EYE_HEIGHT]), (rays @ rotation.T).ravel(), groups,
                           1, env.model.body("agent").id, geom, dist, None, len(rays), 1e3)
        far = env.config.depth_far
        expected = np.minimum(np.where(dist < 0, far, dist) / far, 1.0).reshape(env.config.depth_shape)
        assert env.depth_at(x, y, yaw) == pytest.approx(expected, abs=1e-9)
    env.close()


def test_step_depth_equals_depth_at_the_pose():
    """Steps take depth from the camera's culling rays; it is the depth ``depth_at`` casts on its own."""
    env = navrl.make_env("static_large", seed=0, width=40, height=30)
    td = env.reset()
    for a in torch.randint(0, 8, (150,), generator=torch.Generator().manual_seed(0)):
        td.set(keys.ACTION, a)
        _, td = env.step_and_maybe_reset(td)
        assert td[keys.DEPTH].numpy() == pytest.approx(env.depth_at(*env.pose).astype(np.float32), abs=1e-6)
    env.close()


def test_depth_classes_edges():
    values = np.array([0.0, 0.0379, 0.038, 0.1, 0.242, 0.243, 0.9, 1.0])  # edges .038, .094, .175, .243
    assert depth_classes(values).tolist() == [0, 0, 1, 4, 6, 7, 7, 7]


def test_loop_closure_hand_built_trajectory():
    labeler = LoopClosureLabeler(eta1=1.0, eta2=2.0)
    path = [(0, 0), (0.5, 0), (1.5, 0), (2.5, 0), (3.0, 0), (2.0, 0.5), (0.8, 0), (0.2, 0.1), (0.3, 0.0)]
    labels = [labeler.reset(np.array(path[0]))] + [labeler.update(np.array(p)) for p in path[1:]]
    # Steps 1-5 never revisit after going beyond 2; step 6 (0.8, 0) is within 1 of (0, 0)
    # with (3, 0) farther than 2 in between; so are 7 and 8.
    assert labels == [0, 0, 0, 0, 0, 0, 1, 1, 1]
    # Dithering in place is never a loop closure.
    labeler.reset(np.zeros(2))
    assert [labeler.update(np.array([0.1 * (i % 2), 0.0])) for i in range(50)] == [0] * 50
    with pytest.raises(ValueError, match="eta1 < eta2"):
        LoopClosureLabeler(eta1=2.0, eta2=1.0)


def test_loop_closure_matches_the_definition_on_a_random_walk():
    rng = np.random.default_rng(0)
    path = rng.normal(0.0, 0.3, (400, 2)).cumsum(axis=0)
    labeler = LoopClosureLabeler(eta1=1.0, eta2=2.0, capacity=8)  # small: the buffer grows on the way
    labels = [labeler.reset(path[0])] + [labeler.update(p) for p in path[1:]]
    dist = np.linalg.norm(path[:, None] - path[None], axis=-1)
    expected = [int(any(dist[t, a] <= 1.0 and (dist[t, a + 1 : t] > 2.0).any() for a in range(t)))
                for t in range(len(path))]
    assert labels == expected and 0 < sum(expected) < len(path)


def test_loop_closure_resets_at_respawn():
    labeler = LoopClosureLabeler()
    for p in [(0, 0), (3, 0)]:
        labeler.update(np.array(p, dtype=float))
    assert labeler.update(np.zeros(2)) == 1
    assert labeler.reset(np.zeros(2)) == 0 and labeler.update(np.zeros(2)) == 0


def _clearance(env: MazeEnv, x: float, y: float) -> float:
    """Distance from (x, y) to the nearest wall square."""
    best = np.inf
    for r, c in zip(*np.nonzero(env.layout.walls)):
        x0, y1 = c, env.layout.shape[0] - r
        dx = max(x0 - x, 0.0, x - (x0 + 1))
        dy = max((y1 - 1) - y, 0.0, y - y1)
        best = min(best, math.hypot(dx, dy))
    return best


def test_agent_stays_in_free_space_under_random_fuzz():
    env = navrl.make_env("tiny", seed=1, **SMALL)
    env.reset()
    rng = np.random.default_rng(0)
    worst = np.inf
    for _ in range(1500):
        # Long runs of one action reach top speed before hitting walls.
        td = step(env, int(rng.integers(8))) if rng.random() < 0.2 else step(env, FORWARD)
        x, y = td[keys.POSITION].tolist()
        worst = min(worst, _clearance(env, x, y))
    assert worst > AGENT_RADIUS - 0.05  # contacts are soft: a few hundredths of penetration


def test_no_tunnelling_at_ten_times_top_speed():
    env = corridor("#P.G#")
    env.data.qvel[0] = 10 * env.config.motion.top_speed
    for _ in range(10):
        td = step(env, FORWARD)
        assert td[keys.POSITION][0].item() < 4.0 - AGENT_RADIUS + 0.1


def test_serial_and_parallel_env_match():
    def make():
        return navrl.make_env("tiny", seed=3, **SMALL)

    serial = SerialEnv(2, make)
    parallel = ParallelEnv(2, make)
    try:
        actions = torch.randint(0, 8, (15, 2), generator=torch.Generator().manual_seed(0))
        outs = []
        for env in (serial, parallel):
            env.set_seed(7)
            td = env.reset()
            pix = []
            for a in actions:
                td.set(keys.ACTION, a)
                _, td = env.step_and_maybe_reset(td)
                pix.append(td[keys.PIXELS].clone())
            outs.append(torch.stack(pix))
        assert torch.equal(outs[0], outs[1])
    finally:
        serial.close()
        parallel.close()


def test_collector_runs():
    from torchrl.collectors import Collector

    env = navrl.make_env("tiny", seed=0, **SMALL)
    collector = Collector(env, None, frames_per_batch=20, total_frames=40)
    batches = list(collector)
    collector.shutdown()
    assert len(batches) == 2 and batches[0][keys.PIXELS].shape == (20, 16, 16, 3)


def test_bad_config_and_names():
    with pytest.raises(ValueError, match="width must be a positive integer"):
        navrl.make_env("tiny", width=0)
    with pytest.raises(TypeError, match="unknown env override"):
        navrl.make_env("tiny", widht=32)
    with pytest.raises(ValueError, match="unknown maze 'nope'.*static_small"):
        navrl.make_env("nope")
    with pytest.raises(ValueError, match="episode_steps"):
        navrl.make_env("tiny", episode_steps=-1)
