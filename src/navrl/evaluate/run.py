"""``evaluate``: a trained run's test episodes, metrics, figures and video (SPEC sections 6 and 8).

Loads the agent of a run directory (``train_config.json`` + ``checkpoints/last.pt``),
runs it for N episodes on fresh seeds of the maze it trained on, and writes
``eval.json`` (score, goals, latency 1:>1, position decoding, loop closure, depth,
the random and scripted references; every field in docs/evaluation.md) with its
figures and an mp4. With the default ``out``, figures and video go to
``<run_dir>/eval/`` and ``eval.json`` to ``<run_dir>/eval.json``; with ``out=DIR``
everything, ``eval.json`` included, goes to ``DIR``. Every file is written
atomically (temporary file, then ``os.replace``); nothing else in the run
directory is touched.
"""

from __future__ import annotations

import json
import logging
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torchrl.envs import TransformedEnv

import navrl
from navrl.envs.layout import Layout
from navrl.envs.maze_env import MazeEnv
from navrl.evaluate.arms import arm_choice
from navrl.evaluate.config import EvalConfig, EvalError, PolicyMode, PositionLabels
from navrl.evaluate.depth import depth_scores
from navrl.evaluate.episodes import ENV_HZ, AgentActor, Episode, episode_seeds, record_episode
from navrl.evaluate.goal_squares import by_goal_square, goal_square
from navrl.evaluate.latency import episodes_summary
from navrl.evaluate.loop_closure import loop_closure_scores
from navrl.evaluate.position_decoding import DecoderResult, PositionDecoder, decode_positions, split_episodes
from navrl.models import Agent, make_agent
from navrl.models.agents import agent_config
from navrl.train.atomic import RunDirError, atomic_write_text
from navrl.train.checkpoint import CheckpointError, checkpoint_path, load_checkpoint
from navrl.train.config import CONFIG_FILE, AgentSpec, MazeSpec

log = logging.getLogger(__name__)


# ----------------------------------------------------------------- loading
def load_run_spec(run_dir: Path) -> tuple[MazeSpec, AgentSpec]:
    """The maze and the agent a run trained, from its ``train_config.json``.

    Only these two entries are read, so a run written by a version with other
    training options still evaluates.
    """
    if not run_dir.is_dir():
        raise EvalError(f"run_dir {str(run_dir)!r} is not a directory; pass the directory navrl-train wrote "
                        f"(it holds {CONFIG_FILE} and checkpoints/last.pt)")
    path = run_dir / CONFIG_FILE
    if not path.is_file():
        raise EvalError(f"{path} is missing: {run_dir} is not a navrl-train run directory; pass one "
                        f"({CONFIG_FILE}, checkpoints/last.pt)")
    try:
        values = json.loads(path.read_text())
        maze, agent = MazeSpec(**values["maze"]), AgentSpec(**values["agent"])
    except (json.JSONDecodeError, KeyError, TypeError) as err:
        raise EvalError(f"{path} does not hold the maze and agent entries navrl-train writes ({err!r}); "
                        "restore it from the run or retrain") from err
    try:
        agent_config(agent.name, **agent.options)
    except ValueError as err:
        raise EvalError(f"{path}: the run's agent cannot be built here: {err}. Evaluate it with the navrl "
                        "version that trained it, or correct the agent entry of the file") from err
    return maze, agent


def load_agent(path: Path, agent: Agent) -> dict[str, Any]:
    """Loads the checkpoint at ``path`` into ``agent`` (eval mode); returns its counters."""
    try:
        payload = load_checkpoint(path, agent=agent)
    except FileNotFoundError as err:
        raise EvalError(f"no checkpoint at {path}; train the run first (navrl-train hydra.run.dir=...) "
                        "or pass checkpoint=PATH") from err
    except CheckpointError as err:
        detail = str(err).splitlines()[0]  # torch's unpickling errors run over many lines
        raise EvalError(f"cannot evaluate {path}; pass another checkpoint=PATH or retrain the run. "
                        f"Reason: {detail}") from err
    agent.load_state_dict(payload["model"])
    agent.eval()
    return dict(payload.get("counters", {}))


def env_options(cfg: EvalConfig, maze: MazeSpec) -> tuple[str, dict[str, Any]]:
    """The maze to test on and its ``make_env`` keywords.

    The training maze's options with ``cfg.maze_options`` on top; on another maze
    (``cfg.test_maze``)
    only the image size is kept (its own episode length and goal rule apply).
    """
    overrides = {k: v for k, v in cfg.maze_options.items() if v is not None}
    name = cfg.test_maze or maze.name
    if name == maze.name:
        return name, {**maze.kwargs(), **overrides}
    kept = {k: v for k, v in maze.kwargs().items() if k in ("width", "height")}
    return name, {**kept, **overrides}


def check_writable(*folders: Path) -> None:
    """Fails now, not after the episodes, when an output folder cannot be written."""
    for folder in folders:
        try:
            atomic_write_text(folder / ".navrl-eval-probe", "")
            (folder / ".navrl-eval-probe").unlink()
        except RunDirError as err:
            raise EvalError(f"cannot write the evaluation's outputs: {err}. Pass out=DIR to write "
                            "them elsewhere") from err


# ----------------------------------------------------------------- metrics
def position_decoding(episodes: list[Episode], train: list[int], test: list[int], labels: PositionLabels,
                      n_classes: int) -> tuple[DecoderResult, PositionDecoder | None]:
    """Decoder result and fitted decoder on the episodes' representations (h_t, or f_t for FF)."""
    attr = "position_classes" if labels == "grid" else "cells"

    def stack(idx: list[int], name: str) -> np.ndarray:
        parts = [getattr(episodes[i], name) for i in idx]
        return np.concatenate(parts) if parts else np.zeros((0,))

    return decode_positions(stack(train, "hidden"), stack(train, attr), stack(test, "hidden"), stack(test, attr),
                            n_classes=n_classes)


def loop_closure_metrics(agent: Agent, episodes: list[Episode]) -> dict:
    """Loop-closure scores of the L head over every step of ``episodes`` (None, with why, without L)."""
    if "loop_closure" not in agent.heads:
        return {"loop_closure_precision": None, "loop_closure_recall": None, "loop_closure_f1": None,
                "loop_closure_reason": f"agent {agent.name} has no loop-closure head (L); "
                                       "evaluate an agent with L (e.g. nav_a3c_d1d2l)"}
    target = np.concatenate([e.loop_closure for e in episodes])
    prob = np.concatenate([e.loop_prob for e in episodes])
    return loop_closure_scores(target, prob)


def depth_metrics(episodes: list[Episode]) -> dict:
    """Per depth head (``depth_d1``, ``depth_d2``) its :func:`~navrl.evaluate.depth.depth_scores`."""
    out: dict[str, Any] = {}
    for head in (episodes[0].depth_pred if episodes else {}):
        pred = np.concatenate([e.depth_pred[head] for e in episodes])
        out[head] = depth_scores(pred, np.concatenate([e.depth_class for e in episodes]),
                                 np.concatenate([e.depth for e in episodes]))
    return out


def per_episode(layout: Layout, episodes: list[Episode]) -> list[dict]:
    """Seed, goal square, score, steps, goal and fruit counts and goal times of each episode."""
    return [{"seed": e.seed, "goal_square": goal_square(layout, e), "score": e.score, "agent_steps": len(e),
             "goals": len(e.goal_steps), "fruit": int(e.fruit.sum()),
             "goal_times_s": e.goal_times_s.round(4).tolist()} for e in episodes]


def _clean(x: Any) -> Any:
    """JSON-safe: numpy scalars to Python, NaN to None."""
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


# ----------------------------------------------------------------- the evaluation
class Laps:
    """Seconds spent per named phase, logged as each ends."""

    def __init__(self) -> None:
        self.times: dict[str, float] = {}
        self._last = time.monotonic()

    def __call__(self, name: str) -> None:
        now = time.monotonic()
        self.times[name] = round(now - self._last, 2)
        self._last = now
        log.info("%s: %.1f s", name, self.times[name])


def run_episodes(env: TransformedEnv, agent: Agent, seeds: list[int], policy: PolicyMode, *,
                 frames_of: int | None = None) -> list[Episode]:
    """One recorded episode per seed (actions sampled from a generator of the same seed).

    Args:
        frames_of: index of the episode whose frames are kept (for the video), or None.
    """
    # The agent acts on one observation at a time: more intra-op threads only add
    # synchronisation (2.7 ms vs 23 ms per step on 2 busy cores); restored after.
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        episodes = []
        for i, seed in enumerate(seeds):
            actor = AgentActor(agent, policy, torch.Generator().manual_seed(seed))
            episodes.append(record_episode(env, actor, seed=seed, frames=i == frames_of))
            log.info("episode %d/%d: score %g, goals %d", i + 1, len(seeds), episodes[-1].score,
                     len(episodes[-1].goal_steps))
        return episodes
    finally:
        torch.set_num_threads(threads)


def evaluate(cfg: EvalConfig) -> dict[str, Any]:
    """Runs the evaluation ``cfg`` describes, writes its files and returns ``eval.json``'s content.

    Raises:
        EvalError: a run directory without a readable checkpoint or config, an agent
            or maze this version cannot build, an output folder that cannot be written.
    """
    t0 = time.monotonic()
    run_dir = Path(cfg.run_dir)
    maze_spec, agent_spec = load_run_spec(run_dir)
    ckpt = Path(cfg.checkpoint) if cfg.checkpoint is not None else checkpoint_path(run_dir)
    if not ckpt.is_file():
        raise EvalError(f"no checkpoint at {ckpt}; train the run first (navrl-train hydra.run.dir={run_dir}) "
                        "or pass checkpoint=PATH")
    maze, env_kwargs = env_options(cfg, maze_spec)
    env_kwargs.update(agent_config(agent_spec.name, **agent_spec.options).env_options)  # RGBD: the depth image
    try:
        base = navrl.make_env(maze, seed=0, **env_kwargs)
    except (TypeError, ValueError, FileNotFoundError) as err:
        raise EvalError(f"cannot build maze {maze!r} with {env_kwargs}: {err}") from err
    try:
        agent = make_agent(agent_spec.name, base, **agent_spec.options)
        counters = load_agent(ckpt, agent)
        check_writable(cfg.out_dir, cfg.json_path.parent)
    except BaseException:
        base.close()  # its renderer holds a GL context
        raise

    seeds = episode_seeds(cfg.seed, cfg.episodes)
    train_idx, test_idx = split_episodes(cfg.episodes, cfg.decoder_train_fraction)
    showcase = test_idx[0] if test_idx else 0  # held out from the decoder: its belief there is honest
    log.info("evaluating %s (%s) on %s: %d episodes, policy %s", run_dir, agent.name, maze, cfg.episodes, cfg.policy)
    result: dict[str, Any] = {
        "run_dir": str(run_dir), "checkpoint": str(ckpt), "agent": agent.name, "maze": maze,
        "maze_options": env_kwargs, "trained_agent_steps": counters.get("agent_steps"),
        "policy": cfg.policy, "seed": cfg.seed, "env_hz": ENV_HZ,
        "action_repeat": base.config.action_repeat, "episode_env_steps": base.episode_steps,
    }
    laps = Laps()
    env = TransformedEnv(base, agent.make_transform())
    try:
        episodes = run_episodes(env, agent, seeds, cfg.policy, frames_of=showcase if cfg.video else None)
        laps("episodes")
        metrics, decoder = measure(cfg, agent, episodes, train_idx, test_idx, base.layout, laps)
        result.update(metrics)
        result.update(human(cfg, maze, result["score"]))
        if cfg.references:
            result.update(references(cfg, maze, env_kwargs, result["score"]))
        else:
            result.update(references=None, score_random=None, score_scripted=None, score_pct_scripted=None)
        laps("references")
        result.update(write_outputs(cfg, base, agent, maze, episodes, decoder, test_idx, showcase, laps))
    finally:
        env.close()
    result.update(out_dir=str(cfg.out_dir), json_path=str(cfg.json_path), timings_s=laps.times,
                  wall_s=round(time.monotonic() - t0, 2))
    result = _clean(result)
    atomic_write_text(cfg.json_path, json.dumps(result, indent=2) + "\n")
    log.info("wrote %s", cfg.json_path)
    return result


def measure(cfg: EvalConfig, agent: Agent, episodes: list[Episode], train_idx: list[int], test_idx: list[int],
            layout: Layout, laps: Laps) -> tuple[dict[str, Any], PositionDecoder | None]:
    """Score, goals, latency, arm choice, position decoding, loop closure and depth of the recorded ``episodes``.

    Returns:
        the metrics, and the fitted position decoder (None when it could not be fit).
    """
    result: dict[str, Any] = {"agent_steps_per_episode": float(np.mean([len(e) for e in episodes])),
                              **episodes_summary(episodes), **arm_choice(layout, episodes),
                              "by_goal_square": by_goal_square(layout, episodes),
                              "per_episode": per_episode(layout, episodes)}
    g_rows, g_cols = layout.position_grid
    n_classes = {"grid": g_rows * g_cols, "squares": layout.shape[0] * layout.shape[1]}
    decoded, decoder = position_decoding(episodes, train_idx, test_idx, cfg.position_labels,
                                         n_classes[cfg.position_labels])
    other: PositionLabels = "squares" if cfg.position_labels == "grid" else "grid"
    decoded_other, _ = position_decoding(episodes, train_idx, test_idx, other, n_classes[other])
    result.update({
        "position_accuracy": decoded.accuracy, "position_chance": decoded.chance,
        "position_labels": cfg.position_labels, "position_classes": n_classes[cfg.position_labels],
        "position_representation": "f_t" if agent.core is None else "h_t",
        "position_decoder": decoded.to_dict(),
        f"position_accuracy_{other}": decoded_other.accuracy, f"position_chance_{other}": decoded_other.chance,
        "decoder_train_episodes": len(train_idx), "decoder_test_episodes": len(test_idx),
    })
    laps("position_decoding")
    # The L head is not fit here: every episode is a test episode for it.
    result.update(loop_closure_metrics(agent, episodes))
    depth = depth_metrics(episodes)
    main_head = "depth_d2" if "depth_d2" in depth else "depth_d1" if "depth_d1" in depth else None
    result.update(depth=depth, depth_head=main_head,
                  depth_accuracy=depth[main_head]["accuracy"] if main_head else None,
                  depth_chance=depth[main_head]["chance"] if main_head else None)
    return result, decoder


def human(cfg: EvalConfig, maze: str, score: float) -> dict[str, Any]:
    """The recorded human reference on ``maze`` (``cfg.human``) and the score as % of it; ``None`` values without."""
    from navrl.play.record import human_reference

    ref = None
    if cfg.human is not None and Path(cfg.human).exists():
        try:
            ref = human_reference(cfg.human, maze)
        except ValueError as err:
            raise EvalError(f"human={cfg.human}: {err}; fix or move the file, or pass human=null") from err
    return {"score_human": ref["score"] if ref else None, "human_episodes": ref["episodes"] if ref else 0,
            "score_pct_human": 100.0 * score / ref["score"] if ref and ref["score"] else None}


def references(cfg: EvalConfig, maze: str, env_kwargs: dict[str, Any], score: float) -> dict[str, Any]:
    """The random and scripted references on the same seeds, and the score as % of the scripted one."""
    from navrl.evaluate.references import reference_scores

    n_ref = cfg.reference_episodes or cfg.episodes
    refs = reference_scores(maze, env_kwargs, episode_seeds(cfg.seed, n_ref),
                            cache=cfg.references_cache or cfg.out_dir / "references.json")
    scripted = refs["scripted"]["score"]
    return {"references": refs, "score_random": refs["random"]["score"], "score_scripted": scripted,
            "score_pct_scripted": 100.0 * score / scripted if scripted else None}


def write_outputs(cfg: EvalConfig, base: MazeEnv, agent: Agent, maze: str, episodes: list[Episode],
                  decoder: PositionDecoder | None, test_idx: list[int], showcase: int, laps: Laps) -> dict[str, Any]:
    """The figures, the video and ``steps.npz`` that ``cfg`` asks for; ``files`` and ``skipped`` (with why)."""
    out_dir, layout = cfg.out_dir, base.layout
    written: list[str] = []
    skipped: dict[str, str] = {}
    out: dict[str, Any] = {}
    if cfg.figures:
        from navrl.evaluate.figures import save_figures

        files, skipped = save_figures(out_dir, layout, episodes, showcase=showcase, test=test_idx, decoder=decoder,
                                      labels=cfg.position_labels, agent_name=agent.name, maze=maze,
                                      tsne_points=cfg.tsne_points, seed=cfg.seed, random_goal=base.config.random_goal)
        written += [str(p) for p in files]
        laps("figures")
    if cfg.video:
        from navrl.evaluate.video import save_eval_video

        path = save_eval_video(out_dir / "episode.mp4", base, episodes[showcase], decoder=decoder,
                               labels=cfg.position_labels, title=f"{agent.name} on {maze}",
                               fps=ENV_HZ // base.config.action_repeat)
        written.append(str(path))
        out["video_episode_seed"] = episodes[showcase].seed
        laps("video")
    if cfg.save_steps:
        from navrl.evaluate.steps import save_steps

        written.append(str(save_steps(out_dir / "steps.npz", episodes)))
        laps("steps")
    for name, reason in skipped.items():
        log.info("skipped %s: %s", name, reason)
    return {**out, "files": written, "skipped": skipped}
