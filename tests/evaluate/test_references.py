"""Reference scores: the uniform-random policy and the scripted controller through the same metric code."""

from __future__ import annotations

import json

import pytest

from navrl.evaluate import references
from navrl.evaluate.episodes import episode_seeds
from navrl.evaluate.references import reference_scores

OPTIONS = {"width": 32, "height": 32, "episode_steps": 400}


def test_scripted_beats_random_and_the_cache_answers_the_same_question(tmp_path, monkeypatch) -> None:
    cache = tmp_path / "references.json"
    seeds = episode_seeds(0, 2)
    refs = reference_scores("tiny", OPTIONS, seeds, cache=cache)
    scripted, random = refs["scripted"], refs["random"]
    assert scripted["episodes"] == random["episodes"] == 2 and scripted["goals"] == 2
    assert scripted["score"] > random["score"] + 10 and scripted["score"] % 10 == 0
    assert scripted["latency_first_s"] is not None and scripted["latency_first_s"] < 100 / 60 * 4
    assert json.loads(cache.read_text())  # written

    def fail(*args, **kwargs):
        raise AssertionError("measured again instead of read from the cache")

    monkeypatch.setattr(references, "measure_reference", fail)
    assert reference_scores("tiny", OPTIONS, seeds, cache=cache) == refs
    with pytest.raises(AssertionError, match="measured again"):  # other seeds: another measurement
        reference_scores("tiny", OPTIONS, episode_seeds(1, 2), cache=cache)


def test_an_unreadable_cache_is_measured_over(tmp_path) -> None:
    cache = tmp_path / "references.json"
    cache.write_text("{not json")
    refs = reference_scores("tiny", {**OPTIONS, "episode_steps": 80}, [1], cache=cache)
    assert refs["random"]["episodes"] == 1 and json.loads(cache.read_text())


def test_an_edited_layout_is_measured_again(tmp_path, monkeypatch) -> None:
    from navrl.envs.registry import layout_path

    maze = tmp_path / "my_maze.txt"
    text = layout_path("tiny").read_text()
    maze.write_text(text)
    cache = tmp_path / "references.json"
    options = {**OPTIONS, "episode_steps": 80}
    reference_scores(str(maze), options, [1], cache=cache)

    def fail(*args, **kwargs):
        raise AssertionError("measured again")

    monkeypatch.setattr(references, "measure_reference", fail)
    reference_scores(str(maze), options, [1], cache=cache)  # the same layout: from the cache
    maze.write_text(text.replace("#####P#####\n#####P#####\n#####P#####\n#####P#####\n#PPPP",
                                 "#####.#####\n#####P#####\n#####P#####\n#####P#####\n#PPPP", 1))
    with pytest.raises(AssertionError, match="measured again"):
        reference_scores(str(maze), options, [1], cache=cache)
