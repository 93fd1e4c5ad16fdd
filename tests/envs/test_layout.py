"""The ASCII layout format: the shipped mazes, every parse error, grid <-> world."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from navrl.envs.geometry import WALL_THICKNESS
from navrl.envs.layout import Layout, LayoutError, load_layout, parse_layout

MAZES = Path(__file__).resolve().parents[2] / "assets" / "mazes"
NAMES = ("static_small", "static_large", "i_maze", "seek_avoid", "stairway_to_melon", "tiny", "hidden_goal")


def maze(name: str) -> Layout:
    return load_layout(MAZES / f"{name}.txt")


def visible(layout: Layout, a: tuple[int, int], b: tuple[int, int], samples: int = 200) -> bool:
    """Whether the straight segment between two square centres crosses no wall."""
    walls = layout.walls
    (r0, c0), (r1, c1) = a, b
    for t in np.linspace(0.0, 1.0, samples):
        r, c = r0 + 0.5 + t * (r1 - r0), c0 + 0.5 + t * (c1 - c0)
        if walls[int(r), int(c)]:
            return False
    return True


def _neighbours(layout: Layout, square: tuple[int, int]) -> list[tuple[int, int]]:
    walls = layout.walls
    r, c = square
    return [(r + dr, c + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)) if not walls[r + dr, c + dc]]


def _path_to_goal(layout: Layout, start: tuple[int, int]) -> list[tuple[int, int]]:
    """The squares of the shortest path from ``start`` to the goal (breadth first), goal excluded."""
    goal = layout.goals[0]
    parent = {goal: goal}
    frontier = [goal]
    while frontier:
        reached = []
        for square in frontier:
            for n in _neighbours(layout, square):
                if n not in parent:
                    parent[n] = square
                    reached.append(n)
        frontier = reached
    path, square = [], start
    while square != goal:
        path.append(square)
        square = parent[square]
    return path


# -- the shipped layouts ---------------------------------------------------------------


def test_asset_directory_holds_exactly_the_registered_mazes():
    assert sorted(p.stem for p in MAZES.glob("*.txt")) == sorted(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_every_asset_parses_and_is_connected(name):
    layout = maze(name)
    assert layout.name == name
    assert layout.source == str(MAZES / f"{name}.txt")
    assert MAZES.joinpath(f"{name}.txt").read_text().startswith(";")
    n_rows, n_cols = layout.shape
    assert layout.regions.shape == (n_rows, n_cols)
    walls = layout.walls
    assert walls[0].all() and walls[-1].all() and walls[:, 0].all() and walls[:, -1].all()
    # Every open square is reachable from the first spawn: no sealed-off pockets.
    assert layout.reachable_from(layout.spawns[0]).sum() == len(layout.floor)


@pytest.mark.parametrize(
    ("name", "shape", "grid", "steps"),
    [("static_small", (11, 21), (5, 10), 3600), ("static_large", (19, 31), (9, 15), 9000)],
)
def test_static_mazes_are_dmlab_cell_mazes(name, shape, grid, steps):
    layout = maze(name)
    assert layout.shape == shape
    assert layout.position_grid == grid
    assert layout.episode_steps == steps
    walls = layout.walls
    # Cells sit on odd rows and columns and are all open.
    assert not walls[1::2, 1::2].any()
    assert len(layout.goals) == 1
    assert layout.goals[0] in layout.goal_candidates
    n_cells = grid[0] * grid[1]
    # DeepMind Lab's nav_maze_static_01 has a spawn on 43 of its 50 cells.
    cells = {(r, c) for r in range(1, shape[0], 2) for c in range(1, shape[1], 2)}
    assert len(cells & set(layout.spawns)) >= 0.85 * n_cells
    # Spawns near the goal: some start within three squares of it (a random agent's first goals).
    goal_r, goal_c = layout.goals[0]
    assert any(abs(r - goal_r) + abs(c - goal_c) <= 3 for r, c in layout.spawns)
    assert 8 <= len(layout.goal_candidates) - 1 <= n_cells // 3
    kinds = [kind for *_, kind in layout.fruit]
    assert kinds.count("apple") >= 5
    assert 1 <= kinds.count("strawberry") <= 2
    assert set(kinds) == {"apple", "strawberry"}
    assert 3 <= len(layout.cues) <= 5
    assert len({colour for *_, colour in layout.cues}) == len(layout.cues)
    assert 4 <= len(np.unique(layout.regions)) <= 6
    # A maze, not a hall: dead ends exist and more than a third of the squares are walls.
    floor = ~walls
    degree = sum(np.roll(floor, shift, axis) for shift, axis in ((1, 0), (-1, 0), (1, 1), (-1, 1)))
    assert ((degree == 1) & floor).sum() >= 4
    assert walls.mean() > 0.35


def test_static_small_markers_at_known_squares():
    layout = maze("static_small")
    assert layout.goals == [(7, 17)]
    assert len(layout.spawns) == 53 and (7, 15) in layout.spawns  # 48 cells and 5 corridor squares
    assert layout.fruit[0] == (1, 6, "apple")
    assert layout.cues == [(2, 3, 1), (4, 15, 3), (6, 9, 2), (7, 18, 4)]  # every cue on a wall between cells
    assert len(layout.goal_candidates) == 11
    assert layout.regions[1, 1] == 1 and layout.regions[9, 19] == 5  # regions A and E


def test_i_maze_has_four_alcove_goals_and_a_corridor_of_apples():
    layout = maze("i_maze")
    n_rows, n_cols = layout.shape
    assert layout.position_grid == (7, 11)
    assert layout.episode_steps == 3600
    candidates = layout.goal_candidates
    assert candidates == [(1, 1), (1, n_cols - 2), (n_rows - 2, 1), (n_rows - 2, n_cols - 2)]
    assert layout.goals == [(1, 1)]
    # Apples and spawns all lie along the central corridor.
    corridor = n_rows // 2
    assert len(layout.fruit) == 4  # on the openings between the corridor's cells
    assert {r for r, _, _ in layout.fruit} == {corridor}
    assert {kind for *_, kind in layout.fruit} == {"apple"}
    assert {r for r, _ in layout.spawns} == {corridor}
    assert len(layout.spawns) == 3
    # The four arms are mirror images; only the sparse cues tell them apart.
    walls = layout.walls
    assert np.array_equal(walls, walls[::-1]) and np.array_equal(walls, walls[:, ::-1])
    assert np.array_equal(layout.regions, layout.regions[::-1])
    assert np.array_equal(layout.regions, layout.regions[:, ::-1])
    assert len({colour for *_, colour in layout.cues}) == 4
    # An alcove goal is hidden: in line of sight only from its own alcove row.
    for square in layout.floor:
        if square[0] not in (1, n_rows - 2):
            assert not any(visible(layout, square, goal) for goal in candidates), square


def test_seek_avoid_is_an_open_arena_of_apples_and_lemons():
    layout = maze("seek_avoid")
    assert layout.shape == (13, 13)
    assert layout.respawn_when_cleared is True
    assert layout.refill_on_respawn is False
    assert layout.episode_steps == 1200
    assert layout.goal_candidates == []
    assert not layout.walls[1:-1, 1:-1].any()
    kinds = [kind for *_, kind in layout.fruit]
    assert set(kinds) == {"apple", "lemon"}
    assert kinds.count("apple") >= 10 and kinds.count("lemon") >= 8
    assert len(layout.spawns) >= 4


def test_stairway_to_melon_order_along_the_corridor():
    layout = maze("stairway_to_melon")
    assert layout.refill_on_respawn is True
    assert layout.respawn_when_cleared is True
    assert layout.goal_candidates == []
    assert {r for r, _ in layout.floor} == {1}  # one thin corridor
    cols = {kind: [c for _, c, k in layout.fruit if k == kind] for kind in ("apple", "lemon", "melon")}
    assert len(cols["apple"]) == 7 and len(cols["lemon"]) == 1 and len(cols["melon"]) == 1
    (decor_row, decor_col), = layout.decor_melons
    spawn_cols = [c for _, c in layout.spawns]
    # dead end with the unreachable melon | 7 apples | spawns | lemon | melon
    assert decor_col < min(cols["apple"])
    assert max(cols["apple"]) < min(spawn_cols)
    assert max(spawn_cols) < cols["lemon"][0] < cols["melon"][0]
    assert layout.walls[decor_row, decor_col]
    assert not layout.reachable_from(layout.spawns[0])[decor_row, decor_col]


def test_tiny_is_a_small_cross_with_the_goal_in_view_from_every_square():
    layout = maze("tiny")
    assert layout.episode_steps == 1200
    assert len(layout.floor) == 17
    assert layout.goals == [(5, 5)]  # the junction
    assert sorted(layout.spawns) == sorted(sq for sq in layout.floor if sq != (5, 5))
    (goal,) = layout.goals
    assert all(visible(layout, square, goal) for square in layout.floor)
    # each arm has its own colour region
    arms = {(2, 5): "north", (5, 2): "west", (5, 8): "east", (8, 5): "south"}
    assert len({int(layout.regions[sq]) for sq in arms}) == 4


# -- grid <-> world ---------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_world_and_square_round_trip(name):
    layout = maze(name)
    n_rows, n_cols = layout.shape
    geo = layout.geometry
    inner = 0.48 * (geo.cols.square or 1.0)  # within a cell or a square of its centre
    for r in range(n_rows):
        for c in range(n_cols):
            x, y = layout.to_world(r, c)
            assert layout.to_square(x, y) == (r, c)
            if geo.notation == "squares" or (r % 2 and c % 2):
                assert layout.to_square(x - inner, y + inner) == (r, c)
                assert layout.to_square(x + inner, y - inner) == (r, c)


def test_cell_notation_puts_cells_one_apart_and_walls_on_their_edges():
    layout = maze("static_small")  # 11 x 21 characters, 5 x 10 cells
    assert layout.geometry.notation == "cells" and layout.extent == (10.0, 5.0)
    assert layout.to_world(1, 1) == (0.5, 4.5) and layout.to_world(1, 3) == (1.5, 4.5)  # neighbouring cells
    assert layout.to_world(1, 2) == (1.0, 4.5)  # the opening between them: a point on the edge
    assert layout.to_world(0, 0) == (0.0, 5.0) and layout.to_world(10, 20) == (10.0, 0.0)  # corners
    # The wall between cells (1, 3) and (1, 5) (character (1, 4)) is WALL_THICKNESS thick about x = 2.
    x0, x1, y0, y1 = layout.geometry.box(1, 4)
    assert (x0, x1) == pytest.approx((2 - WALL_THICKNESS / 2, 2 + WALL_THICKNESS / 2))
    assert (y0, y1) == (4.0, 5.0)
    assert layout.to_square(2.0, 4.5) == (1, 4) and layout.to_square(2.02, 4.5) == (1, 5)


def test_squares_notation_scales_every_character():
    layout = maze("seek_avoid")  # 13 x 13 squares of 1.32 cells: DeepMind Lab's arena area
    assert layout.geometry.notation == "squares" and layout.extent == pytest.approx((13 * 1.32, 13 * 1.32))
    assert layout.to_world(1, 1) == pytest.approx((1.5 * 1.32, 11.5 * 1.32))
    assert layout.geometry.box(0, 0) == pytest.approx((0.0, 1.32, 12 * 1.32, 13 * 1.32))


def test_to_world_puts_the_top_row_at_high_y():
    layout = maze("tiny")  # 11 x 11 squares of 1 cell
    assert layout.to_world(0, 0) == (0.5, 10.5)
    assert layout.to_world(10, 8) == (8.5, 0.5)
    assert layout.to_square(-3.0, 100.0) == (0, 0)  # clamped
    assert layout.to_square(100.0, -3.0) == (10, 10)
    assert layout.cell_index(2, 6) == 2 * 11 + 6
    assert layout.square_of(layout.cell_index(2, 6)) == (2, 6)
    rows, cols = layout.square_of(np.array([0, 28, 120]))
    assert rows.tolist() == [0, 2, 10] and cols.tolist() == [0, 6, 10]


@pytest.mark.parametrize("name", ["static_small", "static_large", "hidden_goal"])
def test_position_class_of_each_maze_cell_is_its_cell_index(name):
    layout = maze(name)
    g_rows, g_cols = layout.position_grid
    for i in range(g_rows):
        for j in range(g_cols):
            assert layout.position_class(*layout.to_world(2 * i + 1, 2 * j + 1)) == i * g_cols + j


def test_position_class_at_known_points():
    layout = maze("static_small")  # 5 x 10 cells, 5 x 10 classes
    assert layout.position_class(0.0, 5.0) == 0  # top-left corner
    assert layout.position_class(10.0, 0.0) == 49  # bottom-right corner
    assert layout.position_class(5.5, 2.5) == 25  # centre: class row 2, column 5
    assert layout.position_class(0.99, 5.0) == 0 and layout.position_class(1.01, 5.0) == 1
    assert layout.position_class(-5.0, 50.0) == 0 and layout.position_class(50.0, -5.0) == 49
    even = parse_layout("######\n#P...#\n#...G#\n######")  # even shape: one class per square
    assert even.position_grid == (4, 6)
    assert even.position_class(*even.to_world(2, 4)) == even.cell_index(2, 4) == 16


# -- parsing details --------------------------------------------------------------------


SIMPLE = "#####\n#P.G#\n#####"


def test_wall_and_floor_aliases_are_normalised():
    layout = parse_layout("*****\n*P G*\n*****")
    assert layout.rows == ("#####", "#P.G#", "#####")
    assert str(layout) == SIMPLE


def test_crlf_and_header_are_accepted():
    text = "; a comment\r\n@episode_steps 60\r\n\r\n" + SIMPLE.replace("\n", "\r\n") + "\r\n"
    layout = parse_layout(text)
    assert layout.rows == parse_layout(SIMPLE).rows
    assert layout.episode_steps == 60


def test_metadata_values():
    text = "@position_grid 2 x 3\n@refill_on_respawn YES\n@respawn_when_cleared no\n" + SIMPLE
    layout = parse_layout(text)
    assert layout.position_grid == (2, 3)
    assert layout.refill_on_respawn is True and layout.respawn_when_cleared is False
    assert layout.episode_steps is None
    assert parse_layout(SIMPLE).position_grid == (1, 2)  # odd shape: its maze cells


def test_default_regions_tile_the_maze_three_by_three():
    regions = parse_layout("#########\n#P.....G#\n#.......#\n#.......#\n#########").regions  # no variations grid
    assert sorted(np.unique(regions).tolist()) == list(range(9))
    assert regions[0, 0] == 0 and regions[0, -1] == 2 and regions[-1, 0] == 6 and regions[-1, -1] == 8


def test_variations_grid_sets_regions():
    layout = parse_layout(SIMPLE + "\n\n..AAB\nZ....\n.....")
    assert layout.regions.tolist() == [[0, 0, 1, 1, 2], [26, 0, 0, 0, 0], [0, 0, 0, 0, 0]]


def test_goal_less_layout_needs_respawn_when_cleared():
    layout = parse_layout("@respawn_when_cleared yes\n#####\n#PAL#\n#####")
    assert layout.goal_candidates == []
    assert [kind for *_, kind in layout.fruit] == ["apple", "lemon"]


# -- every error names file, line and column --------------------------------------------


def check_error(text: str, where: str, *phrases: str) -> None:
    with pytest.raises(LayoutError) as info:
        parse_layout(text, source="maze.txt")
    message = str(info.value)
    assert message.startswith(f"maze.txt:{where}: "), message
    for phrase in phrases:
        assert phrase in message, message


HEADER = "; comment\n@episode_steps 10\n"  # grid rows start on line 3


def test_layout_error_is_a_value_error():
    assert issubclass(LayoutError, ValueError)


def test_unknown_character():
    check_error(HEADER + "#####\n#P.G#\n#.x.#\n#####", "5:3", "unknown character 'x'", "layout.py")


def test_ragged_rows():
    check_error(HEADER + "#####\n#P.G#\n#..#\n#####", "5:5", "ragged rows", "4 characters", "first has 5")
    check_error(HEADER + "#####\n#P.G##\n#####", "4:6", "ragged rows", "6 characters")


def test_no_spawn():
    check_error(HEADER + "#####\n#..G#\n#####", "3", "no spawn square", "'P'")


def test_no_goal_candidate():
    check_error(HEADER + "#####\n#P.A#\n#####", "3", "no goal candidate", "@respawn_when_cleared yes")


def test_goal_unreachable_from_a_spawn():
    check_error(HEADER + "#######\n#P.#.g#\n#######", "4:6",
                "goal square is unreachable", "spawn at line 4, column 2")


def test_spawn_unreachable_from_the_first_spawn():
    check_error("#######\n#PG#.P#\n#######", "2:6", "spawn square is unreachable", "line 2, column 2")


def test_open_border():
    check_error(HEADER + "#####\n#P.G.\n#####", "4:5", "open border", "'.'")
    check_error("#####\n#P.G#\n## ##", "3:3", "open border", "' '")
    check_error("#.###\n#P.G#\n#####", "1:2", "open border")


def test_too_small_and_empty():
    check_error("##\n##", "1", "at least 3 x 3")
    with pytest.raises(LayoutError, match=r"^maze\.txt:\d+: no maze grid found"):
        parse_layout("; only a comment\n\n", source="maze.txt")


@pytest.mark.parametrize(
    ("line", "phrase"),
    [
        ("@position_grid 5by10", "@position_grid '5by10': write it as ROWSxCOLS"),
        ("@position_grid 0x4", "@position_grid '0x4'"),
        ("@episode_steps -3", "@episode_steps '-3': a positive integer"),
        ("@episode_steps 0", "@episode_steps '0'"),
        ("@refill_on_respawn maybe", "@refill_on_respawn 'maybe': write yes or no"),
        ("@respawn_when_cleared", "@respawn_when_cleared '': write yes or no"),
        ("@goal_reward 10", "unknown metadata key @goal_reward"),
    ],
)
def test_bad_metadata(line, phrase):
    check_error(f"; header\n{line}\n" + SIMPLE, "2", phrase)


def test_bad_variations_grid():
    check_error(SIMPLE + "\n\n.....\n.....", "5", "variations grid has 2 rows, the maze has 3")
    check_error(SIMPLE + "\n\n.....\n....\n.....", "6:5", "ragged variations row", "4 characters")
    check_error(SIMPLE + "\n\n.....\n..1..\n.....", "6:3", "unknown variation '1'")
    check_error(SIMPLE + "\n\n.....\n.....\n.....\n\n.....", "9", "unexpected text after the variations grid")


def test_missing_file(tmp_path):
    path = tmp_path / "nope.txt"
    with pytest.raises(LayoutError, match=r"nope\.txt: no such layout file"):
        load_layout(path)


def test_not_utf8_file(tmp_path):
    path = tmp_path / "binary.txt"
    path.write_bytes(b"\xff\xfe#####\n")
    with pytest.raises(LayoutError, match="not a UTF-8 text file"):
        load_layout(path)


def test_load_layout_names_the_file_in_errors(tmp_path):
    path = tmp_path / "mine.txt"
    path.write_text("#####\n#P.x#\n#####\n")
    with pytest.raises(LayoutError) as info:
        load_layout(path)
    assert str(info.value).startswith(f"{path}:2:4: unknown character 'x'")
    path.write_text(SIMPLE + "\n")
    assert load_layout(path).name == "mine"


def test_layouts_compare_by_identity():
    a, b = parse_layout(SIMPLE), parse_layout(SIMPLE)
    assert a == a and a != b
    assert len({a, b}) == 2


def test_hidden_goal_is_a_maze_where_memory_matters():
    layout = maze("hidden_goal")
    assert layout.shape == (7, 11) and layout.position_grid == (3, 5)
    assert not layout.walls[1::2, 1::2].any()
    goal = layout.goals[0]
    spawns = layout.spawns
    # A spawn on every cell but the goal's.
    assert len(spawns) == 14 and goal not in spawns
    hidden = [s for s in spawns if not visible(layout, s, goal)]
    assert len(hidden) >= 2 / 3 * len(spawns)
    junctions = {sq for sq in layout.floor if len(_neighbours(layout, sq)) >= 3}
    through_two = [s for s in spawns if len(junctions.intersection(_path_to_goal(layout, s))) >= 2]
    assert len(through_two) >= len(spawns) / 2
    dead_ends = [sq for sq in layout.floor if len(_neighbours(layout, sq)) == 1 and sq != goal]
    assert len(dead_ends) >= 2
    assert [kind for *_, kind in layout.fruit] == ["apple"] * 3
