"""The reference scores registered per maze are what the learning benchmark measures."""

from __future__ import annotations

import json
from pathlib import Path
from types import ModuleType

import pytest

from navrl.envs.registry import MAZES, known_scores


def test_every_registered_maze_has_its_references() -> None:
    for maze in MAZES:
        random_score, scripted_score = known_scores(maze)
        assert scripted_score is not None and random_score is not None, maze
        assert scripted_score > random_score, maze
    assert known_scores("my_layout.txt") == (None, None)


def test_registered_references_are_the_benchmarks_measurements() -> None:
    """``python benchmarks/references.py`` wrote them; the registry carries the same values."""
    measured = json.loads((Path(__file__).parents[2] / "benchmarks/results/references.json").read_text())
    assert set(measured) == set(MAZES)
    for maze, row in measured.items():
        assert known_scores(maze) == (row["random_score"], row["scripted_score"]), maze


@pytest.mark.slow
@pytest.mark.parametrize("maze", ["tiny", "hidden_goal"])
def test_registered_references_are_measured(maze: str, learning_benchmark: ModuleType) -> None:
    bench = learning_benchmark
    random_score, scripted_score = known_scores(maze)
    assert bench.random_return(maze, 40) == pytest.approx(random_score, abs=0.01)
    assert bench.scripted_return(maze, 10) == pytest.approx(scripted_score, abs=0.1)
