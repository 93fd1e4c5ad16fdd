"""Which arm an agent enters first after each (re)spawn: "directly returning to the correct branch".

The paper's I-maze evidence of memory (section 5) is that "once the goal is first found,
the [...] agent is capable of directly returning to the correct branch". On a maze whose
spawns all lie on one corridor row and whose goal candidates lie off it (the I-maze),
every segment of an episode (from a spawn or respawn to the next goal, or the episode's
end) starts in the corridor, and the first square it reaches off the corridor's row
lies in one of the arms. An arm is a quadrant of the maze: above or below the corridor
row, left or right of the centre column. So:

- ``arm_choice_first``: of the segments that start an episode (before any goal), the
  share whose first arm is the goal's;
- ``arm_choice_later``: the same share over the segments that follow a goal;
- ``side_choice_first`` and ``side_choice_later``: the same for the side (left or right
  of the centre column) alone, the corridor end the agent turns to.

Each share is averaged per goal arm first, then over the goal arms the episodes drew,
so that every arm weighs the same. Pooled over segments, the arms an agent reaches
quickly would weigh more, for they give more goals an episode, and an agent with no
memory that always turns to one arm first would score above chance after a goal; the
pooled latency to later goals favours such an agent the same way. Balanced, an agent
whose first arm does not depend on the goal scores a quarter (a half for the side)
before and after a goal alike; one that remembers scores 1 after a goal. Segments
that never leave the corridor row count nowhere. On other mazes every value is None,
with the reason.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from navrl.envs.layout import Layout
from navrl.evaluate.episodes import Episode

KEYS = ("arm_choice_first", "arm_choice_later", "side_choice_first", "side_choice_later")


def corridor_row(layout: Layout) -> int | None:
    """The row every spawn lies on, when no goal candidate lies on it; else None."""
    rows = {r for r, _ in layout.spawns}
    goal_rows = {r for r, _ in layout.goal_candidates}
    if len(rows) != 1 or not goal_rows or rows & goal_rows:
        return None
    return rows.pop()


def arm_of(row: int, col: int, corridor: int, n_cols: int) -> tuple[bool, bool]:
    """(above the corridor row, right of the centre column) of square ``(row, col)``."""
    return row < corridor, 2 * col > n_cols - 1


def first_arms(episode: Episode, corridor: int, layout: Layout) -> list[tuple[bool, bool] | None]:
    """Per segment of ``episode``, the arm of the first square it reaches off the corridor row (None: never)."""
    rows, cols = layout.square_of(np.asarray(episode.cells))
    n_cols = layout.shape[1]
    starts = np.flatnonzero(episode.respawned)[1:]  # step 0 starts the first segment
    out: list[tuple[bool, bool] | None] = []
    for seg_rows, seg_cols in zip(np.split(rows, starts), np.split(cols, starts)):
        off = np.flatnonzero(seg_rows != corridor)
        out.append(arm_of(int(seg_rows[off[0]]), int(seg_cols[off[0]]), corridor, n_cols) if off.size else None)
    return out


def arm_choice(layout: Layout, episodes: Sequence[Episode]) -> dict:
    """The shares above, their segment counts, and ``arm_choice_reason`` (None where they apply)."""
    corridor = corridor_row(layout)
    reason = None
    if corridor is None:
        reason = (f"layout {layout.name!r} is not I-maze-shaped: its spawns do not all lie on one corridor row "
                  "with every goal candidate off it")
    elif any(e.goal_cell < 0 for e in episodes):
        reason = "an episode has no goal to choose an arm for"
    if reason is not None:
        return {**dict.fromkeys(KEYS), "arm_choice_first_n": 0, "arm_choice_later_n": 0, "arm_choice_reason": reason}
    n_cols = layout.shape[1]
    # hits[when][goal arm]: per segment, (entered the goal's arm first, turned to its side first)
    hits: dict[str, dict[tuple[bool, bool], list[tuple[bool, bool]]]] = {"first": {}, "later": {}}
    for e in episodes:
        goal = arm_of(*layout.square_of(e.goal_cell), corridor, n_cols)
        for k, arm in enumerate(first_arms(e, corridor, layout)):
            if arm is not None:
                hits["first" if k == 0 else "later"].setdefault(goal, []).append((arm == goal, arm[1] == goal[1]))
    out: dict = {}
    for when, by_goal in hits.items():
        per_goal = [np.mean(pairs, axis=0) for pairs in by_goal.values()]
        arm, side = np.mean(per_goal, axis=0) if per_goal else (None, None)
        out[f"arm_choice_{when}"] = None if arm is None else float(arm)
        out[f"side_choice_{when}"] = None if side is None else float(side)
        out[f"arm_choice_{when}_n"] = sum(len(pairs) for pairs in by_goal.values())
    return {**out, "arm_choice_reason": None}
