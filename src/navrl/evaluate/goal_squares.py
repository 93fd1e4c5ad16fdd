"""Score and latency per goal square: where on a random-goal maze the agent finds the goal.

On a maze that draws its goal every episode (Random Goal 1 and 2, the I-maze) the
pooled goals and latency hide which goals the agent has learned: an agent that homes
on the goals of one half of the maze and searches the other half in vain scores the
same as one that finds every goal half the time. ``by_goal_square`` splits the test
episodes by the square of their goal: per square (``[row, col]`` of the layout), the
episodes that drew it, those that reached it at least once, the mean goal reaches per
episode and the latency 1:>1 over its episodes, all from
:func:`navrl.evaluate.latency.episodes_summary`. On a static maze it has one entry.
"""

from __future__ import annotations

from collections.abc import Sequence

from navrl.envs.layout import Layout
from navrl.evaluate.episodes import Episode
from navrl.evaluate.latency import episodes_summary


def goal_square(layout: Layout, episode: Episode) -> list[int] | None:
    """``[row, col]`` of the episode's goal; None for a maze without one."""
    return None if episode.goal_cell < 0 else list(layout.square_of(int(episode.goal_cell)))


def by_goal_square(layout: Layout, episodes: Sequence[Episode]) -> list[dict]:
    """One entry per goal square the episodes drew, in row-major order (see the module docstring)."""
    groups: dict[int, list[Episode]] = {}
    for e in episodes:
        if e.goal_cell >= 0:
            groups.setdefault(int(e.goal_cell), []).append(e)
    out = []
    for _, group in sorted(groups.items()):
        s = episodes_summary(group)
        out.append({"goal_square": goal_square(layout, group[0]), "episodes": s["episodes"], "found": s["goals"],
                    "goals_per_episode": s["goals_per_episode"], "latency_first_s": s["latency_first_s"],
                    "latency_later_s": s["latency_later_s"]})
    return out
