"""Score, goals and the latency 1:>1 of Table 1 (paper, section 5).

"Latency 1:>1 is the average time to the first goal acquisition vs. the average time
to all subsequent goal acquisitions." Here, on the env's 60 Hz clock:

- the first latency of an episode is the time from its start to its first goal;
- each later latency is the time from a respawn to the next goal, i.e. between
  consecutive goals (the respawn happens on the goal's env step);
- ``latency_first_s`` is the mean of the first latencies of the episodes that reach
  the goal at least once; ``latency_later_s`` the mean of all later latencies pooled
  over episodes (each goal counts once, as in "all subsequent goal acquisitions").

Episodes without a goal count in ``goals`` only; the time after the last goal of an
episode, which did not end in a goal, counts nowhere.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def episode_latencies(goal_times_s: Sequence[float]) -> tuple[float | None, list[float]]:
    """First and later latencies of one episode from the times (s since its start) of its goals."""
    times = np.sort(np.asarray(goal_times_s, dtype=float))
    if times.size == 0:
        return None, []
    return float(times[0]), np.diff(times).tolist()


def latency_summary(goal_times_s: Sequence[Sequence[float]]) -> dict:
    """``latency_first_s``, ``latency_later_s`` (None when there is nothing to average) and their counts.

    Args:
        goal_times_s: per episode, the seconds from its start to each of its goals.
    """
    first, later = [], []
    for times in goal_times_s:
        f, rest = episode_latencies(times)
        if f is not None:
            first.append(f)
        later.extend(rest)
    return {
        "latency_first_s": float(np.mean(first)) if first else None,
        "latency_later_s": float(np.mean(later)) if later else None,
        "latency_first_n": len(first),
        "latency_later_n": len(later),
    }


def score_summary(scores: Sequence[float], goal_counts: Sequence[int]) -> dict:
    """Mean score, its standard deviation, and goals: episodes with at least one goal, out of N."""
    scores = np.asarray(scores, dtype=float)
    goal_counts = np.asarray(goal_counts, dtype=int)
    n = len(scores)
    reached = int((goal_counts > 0).sum())
    return {
        "episodes": n,
        "score": float(scores.mean()) if n else None,
        "score_std": float(scores.std()) if n else None,
        "goals": reached,
        "goals_fraction": reached / n if n else None,
        "goals_per_episode": float(goal_counts.mean()) if n else None,
    }


def episodes_summary(episodes: Sequence) -> dict:
    """:func:`score_summary` and :func:`latency_summary` of recorded :class:`~navrl.evaluate.episodes.Episode` s."""
    return {
        **score_summary([e.score for e in episodes], [len(e.goal_steps) for e in episodes]),
        **latency_summary([e.goal_times_s for e in episodes]),
    }
