"""The paper's Tables 1 and 2 (Mirowski et al., 2017), keyed by navrl's maze names and agent labels.

Table 1 gives, per maze and agent, the mean over the top 5 of 64 hyperparameter
samples of AUC, Score and % Human, and for the single best agent its test over 100
episodes: Goals, Position Acc, Latency 1:>1 (seconds) and Score. Table 2 gives the
AUC of the navigation architectures. Budgets: up to 25M agent steps (100M frames at
an action repeat of 4). navrl's reports print these beside their own values.
"""

from __future__ import annotations

from dataclasses import dataclass

#: navrl's maze name -> the paper's.
MAZES = {"i_maze": "I-Maze", "static_small": "Static 1", "static_large": "Static 2",
         "random_goal_small": "Random Goal 1", "random_goal_large": "Random Goal 2"}
#: The paper's training budget, agent steps (Figure 3's x axis: 100M frames, action repeat 4).
BUDGET_STEPS = 25_000_000


@dataclass(frozen=True)
class Table1Row:
    """One row of the paper's Table 1 (``None`` where the paper gives no value)."""

    auc: float
    score: float
    pct_human: float | None
    goals: int
    position_acc: float
    latency_first_s: float
    latency_later_s: float
    eval_score: float


#: (maze, agent label) -> Table 1's row. Episodes: 100 for every test.
TABLE1: dict[tuple[str, str], Table1Row] = {
    ("i_maze", "ff_a3c*"): Table1Row(75.5, 98, None, 94, 42.2, 9.3, 9.0, 102),
    ("i_maze", "lstm_a3c*"): Table1Row(112.4, 244, None, 100, 87.8, 15.3, 3.2, 203),
    ("i_maze", "nav_a3c_d1l*"): Table1Row(169.7, 266, None, 100, 68.5, 10.7, 2.7, 252),
    ("i_maze", "nav_a3c_d2"): Table1Row(203.5, 268, None, 100, 62.3, 8.8, 2.5, 269),
    ("i_maze", "nav_a3c_d1d2l"): Table1Row(199.9, 258, None, 100, 61.0, 9.9, 2.5, 251),
    ("static_small", "ff_a3c*"): Table1Row(41.3, 79, 83, 100, 64.3, 8.8, 8.7, 84),
    ("static_small", "lstm_a3c*"): Table1Row(44.3, 98, 103, 100, 88.6, 6.1, 5.9, 110),
    ("static_small", "nav_a3c_d2"): Table1Row(104.3, 119, 125, 100, 95.4, 5.9, 5.4, 122),
    ("static_small", "nav_a3c_d1d2l"): Table1Row(102.3, 116, 122, 100, 94.5, 5.9, 5.4, 123),
    ("static_large", "ff_a3c*"): Table1Row(35.8, 81, 47, 100, 55.6, 24.2, 22.9, 111),
    ("static_large", "lstm_a3c*"): Table1Row(46.0, 153, 91, 100, 80.4, 15.5, 14.9, 155),
    ("static_large", "nav_a3c_d2"): Table1Row(157.6, 200, 116, 100, 94.0, 10.9, 11.0, 202),
    ("static_large", "nav_a3c_d1d2l"): Table1Row(156.1, 192, 112, 100, 92.6, 11.1, 12.0, 192),
    ("random_goal_small", "ff_a3c*"): Table1Row(37.5, 61, 57.5, 88, 51.8, 11.0, 9.9, 64),
    ("random_goal_small", "lstm_a3c*"): Table1Row(46.6, 65, 61.3, 85, 51.1, 11.1, 9.2, 66),
    ("random_goal_small", "nav_a3c_d2"): Table1Row(71.1, 96, 91, 100, 85.5, 14.0, 7.1, 91),
    ("random_goal_small", "nav_a3c_d1d2l"): Table1Row(64.2, 81, 76, 81, 83.7, 11.5, 7.2, 74.6),
    ("random_goal_large", "ff_a3c*"): Table1Row(50.0, 69, 40.1, 93, 30.0, 27.3, 28.2, 77),
    ("random_goal_large", "lstm_a3c*"): Table1Row(37.5, 57, 32.6, 74, 33.4, 21.5, 29.7, 51.3),
    ("random_goal_large", "nav_a3c_d1l*"): Table1Row(62.5, 90, 52.3, 90, 51.0, 17.9, 18.4, 106),
    ("random_goal_large", "nav_a3c_d2"): Table1Row(82.1, 103, 59, 79, 72.4, 15.4, 15.0, 109),
    ("random_goal_large", "nav_a3c_d1d2l"): Table1Row(78.5, 91, 53, 74, 81.5, 15.9, 16.0, 102),
}

_TABLE2_AGENTS = ("nav_a3c*", "nav_a3c_d1", "nav_a3c_d2", "nav_a3c_d1d2", "nav_a3c_r*", "nav_a3c_rd2")
_TABLE2_ROWS = {
    "i_maze": (143.3, 196.7, 203.5, 197.2, 128.2, 191.8),
    "static_small": (60.1, 103.2, 104.3, 100.3, 86.9, 105.1),
    "static_large": (59.9, 153.1, 157.6, 151.6, 100.6, 155.5),
    "random_goal_small": (45.5, 57.6, 71.1, 63.2, 54.4, 72.3),
    "random_goal_large": (37.0, 66.0, 82.1, 75.1, 68.3, 80.1),
}
#: maze -> agent label -> Table 2's AUC.
TABLE2: dict[str, dict[str, float]] = {m: dict(zip(_TABLE2_AGENTS, v)) for m, v in _TABLE2_ROWS.items()}


def paper_auc(maze: str, agent: str) -> float | None:
    """The paper's AUC for this agent on this maze: Table 1's, else Table 2's; ``None`` if it has none."""
    row = TABLE1.get((maze, agent))
    return row.auc if row else TABLE2.get(maze, {}).get(agent)
