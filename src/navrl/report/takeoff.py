"""Take-off: the agent step at which a learning curve first holds a multiple of its maze's random score.

On a maze a run learns, the curve stays near the uniform-random score for a
while and then climbs; over a fixed budget the AUC weighs where that climb starts
as heavily as the level it reaches
(docs/experiments.md#2026-12-16-to-12-18-hidden_goal--target-1-where-it-stands).
The take-off step separates the two: the end of the first
window at which the mean of the curve over the trailing ``span`` agent steps is
at least ``factor`` times the maze's random score (``navrl.envs.registry``). It is
``None`` for a curve that never gets there and for a maze without a random score.
"""

from __future__ import annotations

import numpy as np

from navrl.envs.registry import known_scores

#: The multiple of the random score that counts as learned (issue targets: "5 x random").
TAKEOFF_FACTOR = 5.0
#: Agent steps of the trailing mean: four 12.5k windows, so one lucky window counts for a quarter.
TAKEOFF_SPAN = 50_000


def takeoff_threshold(maze: str, factor: float = TAKEOFF_FACTOR) -> float | None:
    """``factor`` x the maze's random score, or ``None`` when the maze has none."""
    random_score = known_scores(maze)[0]
    return None if random_score is None else factor * random_score


def takeoff_step(agent_steps: np.ndarray, mean_return: np.ndarray, threshold: float | None, *,
                 span: int = TAKEOFF_SPAN) -> int | None:
    """The first window end ``t >= span`` whose windows in ``(t - span, t]`` average at least ``threshold``.

    Args:
        agent_steps: window ends, increasing (a run's curve, windows with a finished episode).
        mean_return: the curve's value at those ends.
        threshold: the score to hold; ``None`` gives ``None``.
        span: agent steps of the trailing mean.
    """
    if threshold is None:
        return None
    steps = np.asarray(agent_steps, dtype=np.int64)
    values = np.asarray(mean_return, dtype=np.float64)
    for i in np.flatnonzero(steps >= span):
        inside = (steps > steps[i] - span) & (steps <= steps[i])
        if values[inside].mean() >= threshold:
            return int(steps[i])
    return None
