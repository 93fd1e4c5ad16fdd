"""``evaluate`` end to end on a tiny checkpoint: every file, every number, and clear errors for bad input."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest
from PIL import Image

from navrl.evaluate.config import EvalConfig, EvalError
from navrl.evaluate.run import evaluate
from navrl.evaluate.steps import load_steps

EPISODES = 3
FIGURES = {"trajectories.png", "value.png", "position_decoding.png", "depth.png", "loop_closure.png"}


def _snapshot(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture
def run(tmp_path, trained_run) -> Path:
    return Path(shutil.copytree(trained_run, tmp_path / "run"))


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory, trained_run) -> tuple[Path, dict, dict[str, str]]:
    run = Path(shutil.copytree(trained_run, tmp_path_factory.mktemp("eval") / "run"))
    before = _snapshot(run)
    result = evaluate(EvalConfig(run_dir=str(run), episodes=EPISODES, reference_episodes=2, seed=0))
    return run, result, before


def test_eval_writes_every_file_beside_an_untouched_run(evaluated) -> None:
    run, result, before = evaluated
    after = _snapshot(run)
    assert {k: v for k, v in after.items() if k in before} == before  # nothing of the run changed
    new = set(after) - set(before)
    assert new == {"eval.json", "eval/references.json", "eval/episode.mp4", *(f"eval/{f}" for f in FIGURES)}
    for name in FIGURES:
        with Image.open(run / "eval" / name) as im:
            assert im.size[0] > 300 and im.size[1] > 150
    assert (run / "eval" / "episode.mp4").stat().st_size > 10_000
    assert sorted(Path(f).name for f in result["files"]) == sorted(FIGURES | {"episode.mp4"})
    assert set(result["skipped"]) == {"tsne.png"}
    assert json.loads((run / "eval.json").read_text()) == result


def test_eval_json_holds_the_papers_metrics_consistently(evaluated) -> None:
    _, r, _ = evaluated
    assert r["agent"] == "nav_a3c_d1d2l" and r["maze"] == "tiny" and r["trained_agent_steps"] == 120
    assert r["episodes"] == EPISODES and len(r["per_episode"]) == EPISODES
    # 160 env steps at repeat 4: 40 agent steps, one more for each respawn (it cuts a repeat short).
    steps = [e["agent_steps"] for e in r["per_episode"]]
    assert all(40 <= s <= 40 + e["goals"] for s, e in zip(steps, r["per_episode"]))
    assert r["agent_steps_per_episode"] == pytest.approx(sum(steps) / len(steps))
    assert r["score"] == pytest.approx(sum(e["score"] for e in r["per_episode"]) / EPISODES)
    assert r["goals"] == sum(e["goals"] > 0 for e in r["per_episode"])
    # tiny's goal is fixed at the junction: one goal square, holding every episode
    assert all(e["goal_square"] == [5, 5] for e in r["per_episode"])
    [square] = r["by_goal_square"]
    assert square["goal_square"] == [5, 5] and square["episodes"] == EPISODES and square["found"] == r["goals"]
    assert square["latency_first_s"] == r["latency_first_s"]
    assert r["decoder_train_episodes"] + r["decoder_test_episodes"] == EPISODES
    assert 0.0 <= r["position_accuracy"] <= 1.0 and r["position_classes"] == 25
    assert r["position_decoder"]["n_test"] == 40 * r["decoder_test_episodes"]
    assert r["loop_closure_steps"] == sum(steps)  # every episode's steps: the L head is not fit here
    assert r["loop_closure_f1"] is None or 0 <= r["loop_closure_f1"] <= 1
    assert set(r["depth"]) == {"depth_d1", "depth_d2"} and r["depth_head"] == "depth_d2"
    assert r["depth_accuracy"] == r["depth"]["depth_d2"]["accuracy"]
    scripted, random = r["references"]["scripted"], r["references"]["random"]
    assert scripted["episodes"] == 2 and r["score_scripted"] == scripted["score"] > random["score"]
    assert r["score_pct_scripted"] == pytest.approx(100 * r["score"] / r["score_scripted"])
    for key in ("score", "goals", "latency_first_s", "latency_later_s", "position_accuracy", "loop_closure_f1"):
        assert key in r  # SPEC section 8


def test_same_seed_same_numbers_and_out_puts_everything_in_one_folder(tmp_path, evaluated, run) -> None:
    _, first, _ = evaluated
    out = tmp_path / "out"
    again = evaluate(EvalConfig(run_dir=str(run), episodes=EPISODES, reference_episodes=2, seed=0, out=str(out),
                                figures=False, video=False, save_steps=True))
    assert [e["score"] for e in again["per_episode"]] == [e["score"] for e in first["per_episode"]]
    assert again["position_accuracy"] == first["position_accuracy"]
    assert sorted(p.name for p in out.iterdir()) == ["eval.json", "references.json", "steps.npz"]
    steps = load_steps(out / "steps.npz")
    assert [e.score for e in steps] == [e["score"] for e in first["per_episode"]]
    assert steps[0].hidden.shape == (40, 256) and set(steps[0].depth_pred) == {"depth_d1", "depth_d2"}
    assert not (run / "eval.json").exists() and not (run / "eval").exists()


def test_greedy_policy_is_recorded(tmp_path, run) -> None:
    r = evaluate(EvalConfig(run_dir=str(run), episodes=2, policy="greedy", out=str(tmp_path / "g"),
                            figures=False, video=False, references=False))
    assert r["policy"] == "greedy" and r["score_pct_scripted"] is None and r["references"] is None


def test_the_rgbd_agent_is_evaluated_on_the_depth_image(tmp_path, make_trained_run) -> None:
    run = make_trained_run(tmp_path / "rgbd", agent_name="nav_a3c_rgbd", updates=1)
    r = evaluate(EvalConfig(run_dir=str(run), episodes=2, out=str(tmp_path / "e"), figures=False, video=False,
                            references=False))
    assert r["agent"] == "nav_a3c_rgbd" and r["episodes"] == 2


def test_recorded_human_episodes_give_the_score_as_percent_of_human(tmp_path, run) -> None:
    from navrl.play.record import HumanEpisode, write_session

    episodes = [HumanEpisode(seed=i, complete=c, actions=[4], rewards=[s], trajectory=[[0, 0, 0]] * 2,
                             goal_times_s=[], env_steps=4, map_shown=False, started="2026-12-16T00:00:00")
                for i, (s, c) in enumerate([(100.0, True), (50.0, True), (900.0, False)])]
    write_session(tmp_path / "human" / "me.json", "tiny", {}, episodes)
    r = evaluate(EvalConfig(run_dir=str(run), episodes=2, out=str(tmp_path / "e"), figures=False, video=False,
                            references=False, human=str(tmp_path / "human")))
    assert r["score_human"] == 75.0 and r["human_episodes"] == 2
    assert r["score_pct_human"] == pytest.approx(100.0 * r["score"] / 75.0)
    none = evaluate(EvalConfig(run_dir=str(run), episodes=2, out=str(tmp_path / "f"), figures=False, video=False,
                               references=False, human=str(tmp_path / "nobody")))
    assert none["score_human"] is None and none["score_pct_human"] is None


@pytest.mark.parametrize("values, match", [
    ({"episodes": 0}, "episodes must be a positive integer"),
    ({"episodes": -5}, "episodes must be a positive integer"),
    ({"episodes": "ten"}, "episodes must be a positive integer"),
    ({"policy": "argmax"}, "policy must be 'sample'"),
    ({"position_labels": "rooms"}, "position_labels must be"),
    ({"decoder_train_fraction": 1.0}, r"in \(0, 1\)"),
    ({"video": "yes"}, "video must be true or false"),
])
def test_bad_options_name_the_problem(values, match) -> None:
    with pytest.raises(EvalError, match=match):
        EvalConfig(run_dir="runs/x", **values)


def test_unknown_option_lists_the_valid_ones() -> None:
    with pytest.raises(EvalError, match=r"unknown eval option\(s\) \['epsiodes'\].*'episodes'"):
        EvalConfig.from_dict({"run_dir": "x", "epsiodes": 3})


def test_a_run_without_a_checkpoint_says_how_to_get_one(run) -> None:
    shutil.rmtree(run / "checkpoints")
    with pytest.raises(EvalError, match=r"no checkpoint at .*last\.pt; train the run first"):
        evaluate(EvalConfig(run_dir=str(run), episodes=1))
    assert not (run / "eval").exists()


def test_a_corrupt_checkpoint_is_refused_and_left_alone(run) -> None:
    ckpt = run / "checkpoints" / "last.pt"
    ckpt.write_bytes(b"not a checkpoint")
    with pytest.raises(EvalError, match="pass another checkpoint=PATH.*not a readable navrl checkpoint"):
        evaluate(EvalConfig(run_dir=str(run), episodes=1))
    assert ckpt.read_bytes() == b"not a checkpoint"


@pytest.mark.parametrize("agent, message", [
    ("nav_a3c_d9", "unknown agent 'nav_a3c_d9'.*navrl version that trained it"),  # no such agent
    ("nav_a3c_d2", "retrain the run.*written for agent 'nav_a3c_d1d2l'.*not 'nav_a3c_d2'"),  # another agent's weights
])
def test_a_run_whose_agent_does_not_fit_is_refused(run, agent: str, message: str) -> None:
    path = run / "train_config.json"
    values = json.loads(path.read_text())
    values["agent"]["name"] = agent
    path.write_text(json.dumps(values))
    with pytest.raises(EvalError, match=message):
        evaluate(EvalConfig(run_dir=str(run), episodes=1))


def test_not_a_run_directory(tmp_path) -> None:
    with pytest.raises(EvalError, match="is not a directory"):
        evaluate(EvalConfig(run_dir=str(tmp_path / "missing")))
    with pytest.raises(EvalError, match="train_config.json is missing"):
        evaluate(EvalConfig(run_dir=str(tmp_path)))


def test_an_unwritable_output_folder_fails_before_the_episodes(tmp_path, run) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(EvalError, match="cannot write the evaluation's outputs.*Pass out=DIR"):
        evaluate(EvalConfig(run_dir=str(run), episodes=1, out=str(blocker / "eval")))


def test_another_maze_with_several_goals_gets_its_tsne(tmp_path, run) -> None:
    r = evaluate(EvalConfig(run_dir=str(run), episodes=4, test_maze="i_maze", maze_options={"episode_steps": 120},
                            out=str(tmp_path / "i"), video=False, references=False))
    assert r["maze"] == "i_maze" and r["maze_options"] == {"width": 32, "height": 32, "episode_steps": 120}
    assert r["position_classes"] == 77 and "tsne.png" not in r["skipped"]
    with Image.open(tmp_path / "i" / "tsne.png") as im:
        assert im.size == (700, 600)
