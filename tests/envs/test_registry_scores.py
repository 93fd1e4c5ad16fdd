"""The reference scores registered per maze are what the learning benchmark measures."""

from __future__ import annotations

from types import ModuleType

import pytest

from navrl.envs.registry import MAZES, known_scores


def test_every_registered_maze_has_its_references() -> None:
    for maze in MAZES:
        random_score, scripted_score = known_scores(maze)
        assert scripted_score is not None and random_score is not None, maze
        assert scripted_score > random_score, maze
    assert known_scores("my_layout.txt") == (None, None)


@pytest.mark.slow
@pytest.mark.parametrize("maze", ["tiny", "hidden_goal"])
def test_registered_references_are_measured(maze: str, learning_benchmark: ModuleType) -> None:
    bench = learning_benchmark
    random_score, scripted_score = known_scores(maze)
    assert bench.random_return(maze, 40) == pytest.approx(random_score, abs=0.01)
    assert bench.scripted_return(maze, 10) == pytest.approx(scripted_score, abs=0.1)
