"""navrl-play headless: keys to actions, the loop driven by injected key events, recordings that replay."""

from __future__ import annotations

import json

import pytest

from navrl.envs.actions import ACTION_NAMES
from navrl.play.controls import action_for, controls
from navrl.play.record import human_reference, read_session, replay

EPISODE = {"episode_steps": 1000, "width": 32, "height": 32}  # 250 agent steps


@pytest.fixture(autouse=True)
def _headless(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")


@pytest.mark.parametrize("keys, action", [
    (["w"], "forward"), (["up"], "forward"), (["s"], "backward"), (["down"], "backward"),
    (["a"], "look_left"), (["left"], "look_left"), (["d"], "look_right"), (["right"], "look_right"),
    (["q"], "strafe_left"), (["e"], "strafe_right"),
    (["left shift", "a"], "strafe_left"), (["right shift", "right"], "strafe_right"),
    (["w", "a"], "forward_look_left"), (["up", "right"], "forward_look_right"),
    (["w", "left shift", "d"], "strafe_right"),  # shift makes the look a strafe; forward + strafe: strafing wins
    (["w", "s", "a"], "look_left"),  # opposite keys cancel
    (["a", "d"], None), ([], None), (["x", "space"], None),
])
def test_key_combinations_map_to_the_agents_actions(keys, action) -> None:
    got = action_for(controls(keys))
    assert (None if got is None else ACTION_NAMES[got]) == action


def _game(tmp_path, script, episodes=3, **kw):
    from navrl.play.game import PlayGame, scripted_events

    return PlayGame("hidden_goal", seed=5, episodes=episodes, out=tmp_path / "s.json", realtime=False,
                    events=scripted_events(script), env_options=EPISODE, **kw)


def test_the_loop_records_what_the_keys_did_and_the_recording_replays(tmp_path) -> None:
    # Episode 1: forward + look left 25 frames, idle frames (no step), then forward to the end.
    # Episode 2: strafing, then Escape (recorded, not complete). Episode 3: quit mid-way.
    script = ([("down", "w"), ("down", "a")] + [("none", "")] * 24 + [("up", "a"), ("up", "w")]
              + [("none", "")] * 10 + [("down", "up")] + [("none", "")] * 230
              + [("down", "e")] + [("none", "")] * 30 + [("down", "escape")]
              + [("down", "s")] + [("none", "")] * 5 + [("quit", "")])
    game = _game(tmp_path, script)
    records = game.run()
    first, second, third = records
    assert first.complete and len(first.actions) == 250 and first.env_steps == 1000
    # down w and down a arrive on two frames: one forward step, then 25 of forward + look left.
    assert ACTION_NAMES[first.actions[0]] == "forward"
    assert {ACTION_NAMES[a] for a in first.actions[1:26]} == {"forward_look_left"}
    assert {ACTION_NAMES[a] for a in first.actions[26:]} == {"forward"}  # the idle frames took no step
    assert not second.complete and {ACTION_NAMES[a] for a in second.actions} == {"strafe_right"}
    assert len(second.actions) == 31
    assert not third.complete and {ACTION_NAMES[a] for a in third.actions} == {"backward"}
    session = read_session(tmp_path / "s.json")
    assert session["maze"] == "hidden_goal" and [e["seed"] for e in session["episodes"]] == [5, 6, 7]
    for episode in session["episodes"]:
        rewards, trajectory = replay(session["maze"], session["env_options"], episode)
        assert rewards == episode["rewards"] and trajectory == episode["trajectory"]
        assert len(trajectory) == len(episode["actions"]) + 1 and episode["score"] == sum(rewards)
    # Only complete episodes make the reference.
    assert human_reference(tmp_path, "hidden_goal") == {"score": first.score, "episodes": 1,
                                                        "files": [str(tmp_path / "s.json")]}
    assert human_reference(tmp_path, "tiny") is None


def test_a_crash_mid_episode_leaves_the_finished_episodes_readable(tmp_path) -> None:
    def script():
        yield ("down", "w")
        for _ in range(300):  # episode 1 ends after 250 steps; episode 2 starts with w released
            yield ("none", "")
        raise RuntimeError("the player's machine fell over")

    frames = script()
    game = _game(tmp_path, iter(()))
    from navrl.play import game as game_module

    def events():
        kind, key = next(frames)
        return game_module.scripted_events([(kind, key)])()

    game._events = events
    with pytest.raises(RuntimeError, match="fell over"):
        game.run()
    session = json.loads((tmp_path / "s.json").read_text())
    assert [e["complete"] for e in session["episodes"]] == [True]
    assert len(session["episodes"][0]["actions"]) == 250


def test_bad_recordings_and_bad_options_say_what_is_wrong(tmp_path) -> None:
    (tmp_path / "x.json").write_text("{not json")
    with pytest.raises(ValueError, match="x.json is not a readable navrl-play recording"):
        human_reference(tmp_path / "x.json", "tiny")
    (tmp_path / "x.json").write_text('{"format": "other"}')
    with pytest.raises(ValueError, match="is not a navrl-play recording"):
        read_session(tmp_path / "x.json")
    with pytest.raises(FileNotFoundError, match="no navrl-play recording"):
        human_reference(tmp_path / "missing", "tiny")
    with pytest.raises(ValueError, match="episodes must be at least 1"):
        _game(tmp_path, [], episodes=0)


def test_the_console_script_names_a_bad_maze(capsys) -> None:
    from navrl.cli.play import main

    assert main(["nowhere"]) == 2
    assert "unknown maze 'nowhere'" in capsys.readouterr().err
