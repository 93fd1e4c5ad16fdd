"""What an evaluation is: :class:`EvalConfig`, checked on construction (SPEC sections 6 and 8).

``conf/eval.yaml`` (``navrl-eval``) holds the same fields with the same defaults;
:class:`EvalError` is what a bad input raises, with a message naming the
problem and the fix.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Literal

PolicyMode = Literal["sample", "greedy"]
PositionLabels = Literal["grid", "squares"]
EVAL_JSON = "eval.json"
EVAL_DIR = "eval"


class EvalError(ValueError):
    """An evaluation that cannot run; the message names the problem and the fix."""


@dataclasses.dataclass
class EvalConfig:
    """What ``navrl-eval`` does.

    Attributes:
        run_dir: a ``navrl-train`` run directory (``train_config.json``, ``checkpoints/last.pt``).
        episodes: test episodes (the paper: 100).
        policy: ``"sample"`` from pi (the paper) or ``"greedy"`` (its argmax).
        seed: the test seeds and the action sampling derive from it.
        out: output directory; default ``<run_dir>/eval`` with ``eval.json`` at
            ``<run_dir>/eval.json``; given, everything goes into it, ``eval.json`` included.
        checkpoint: checkpoint file; default ``<run_dir>/checkpoints/last.pt``.
        test_maze: evaluate on another maze (a registered name or a layout path; the
            image size stays the training one); default the training maze. (Not
            ``maze``: that name is ``navrl-train``'s config group.)
        maze_options: ``make_env`` overrides on top of the training maze's options
            (``None`` values keep them).
        decoder_train_fraction: share of the episodes (the first ones) the position
            decoder is fit on; it is scored on the rest.
        position_labels: ``"grid"``, the layout's position grid (the paper's 50 / 135 / 77
            locations; SPEC section 2), or ``"squares"``, one class per square.
        figures: write the figures.
        video: write the mp4 of one held-out episode.
        references: measure the uniform-random and scripted-controller references.
        reference_episodes: episodes per reference (default ``episodes``), on the first
            of the same seeds.
        references_cache: JSON cache of reference scores; default ``<out>/references.json``.
        human: recorded human episodes (a ``navrl-play`` file or a folder of them); their
            complete episodes on the tested maze give ``score_human`` and the score as %
            of it. The default, ``runs/human``, is where ``navrl-play`` writes; no
            recording there means no human reference. ``null`` turns it off.
        tsne_points: steps embedded by t-SNE (mazes with several goal locations only).
        save_steps: also write every step's record (``steps.npz``, ``navrl.evaluate.steps``;
            large: about 5 kB per agent step before compression).
    """

    run_dir: str
    episodes: int = 100
    policy: PolicyMode = "sample"
    seed: int = 0
    out: str | None = None
    checkpoint: str | None = None
    test_maze: str | None = None
    maze_options: dict[str, Any] = dataclasses.field(default_factory=dict)
    decoder_train_fraction: float = 0.5
    position_labels: PositionLabels = "grid"
    figures: bool = True
    video: bool = True
    references: bool = True
    reference_episodes: int | None = None
    references_cache: str | None = None
    human: str | None = "runs/human"
    tsne_points: int = 1500
    save_steps: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.run_dir, (str, Path)) or not str(self.run_dir):
            raise EvalError(f"run_dir must be the path of a navrl-train run directory, got {self.run_dir!r}")
        self.run_dir = str(self.run_dir)
        if not _positive_int(self.episodes):
            raise EvalError(f"episodes must be a positive integer (the paper uses 100), got {self.episodes!r}")
        if self.policy not in ("sample", "greedy"):
            raise EvalError(f"policy must be 'sample' (the paper) or 'greedy', got {self.policy!r}")
        if self.position_labels not in ("grid", "squares"):
            raise EvalError(f"position_labels must be 'grid' or 'squares', got {self.position_labels!r}")
        if isinstance(self.decoder_train_fraction, bool) or not isinstance(self.decoder_train_fraction, (int, float)) \
                or not 0 < self.decoder_train_fraction < 1:
            raise EvalError(f"decoder_train_fraction must be a number in (0, 1), e.g. 0.5, "
                            f"got {self.decoder_train_fraction!r}")
        if self.reference_episodes is not None and not _positive_int(self.reference_episodes):
            raise EvalError(f"reference_episodes must be a positive integer, or null for as many as episodes, "
                            f"got {self.reference_episodes!r}")
        if not _positive_int(self.tsne_points) or self.tsne_points < 10:
            raise EvalError(f"tsne_points must be an integer of at least 10, got {self.tsne_points!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise EvalError(f"seed must be a non-negative integer, got {self.seed!r}")
        for name in ("figures", "video", "references", "save_steps"):
            if not isinstance(getattr(self, name), bool):
                raise EvalError(f"{name} must be true or false, got {getattr(self, name)!r}")
        if self.test_maze is not None and not isinstance(self.test_maze, str):
            raise EvalError(f"test_maze must be a maze name or layout path, got {self.test_maze!r}")
        if self.human is not None and not isinstance(self.human, (str, Path)):
            raise EvalError(f"human must be the path of navrl-play recordings (a file or a folder) or null, "
                            f"got {self.human!r}")
        if not isinstance(self.maze_options, dict):
            raise EvalError(f"maze_options must be a mapping of make_env overrides, got {self.maze_options!r}")

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> EvalConfig:
        """From a plain mapping (the resolved ``conf/eval.yaml``); unknown keys fail with the valid ones."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(values) - names
        if unknown:
            raise EvalError(f"unknown eval option(s) {sorted(unknown)}; valid: {sorted(names)}")
        return cls(**values)

    @property
    def out_dir(self) -> Path:
        """Where the figures, the video and the reference cache go."""
        return Path(self.out) if self.out is not None else Path(self.run_dir) / EVAL_DIR

    @property
    def json_path(self) -> Path:
        """Where ``eval.json`` goes."""
        return self.out_dir / EVAL_JSON if self.out is not None else Path(self.run_dir) / EVAL_JSON


def _positive_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool) and x > 0
