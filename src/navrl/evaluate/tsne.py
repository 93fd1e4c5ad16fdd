"""t-SNE of the top LSTM's cell activations coloured by goal location (paper, section 5, Figure 8).

"We visualize the agent's policy by applying tSNE dimension reduction to the cell
activations at each step of the agent for each of the four goal locations" (I-maze;
for Nav A3C, the policy-dictating, i.e. top, LSTM). scikit-learn's ``TSNE`` embeds
an even subsample of all steps of all test episodes. Only for mazes with several
goal locations and recurrent agents.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from navrl.envs.layout import Layout
from navrl.evaluate.episodes import Episode


def tsne_skip_reason(layout: Layout, episodes: list[Episode], *, random_goal: bool = True) -> str | None:
    """Why there is no t-SNE figure for these episodes, or None when there is one.

    Args:
        layout: the maze.
        episodes: the test episodes.
        random_goal: whether the env draws the goal at each reset (``MazeConfig.random_goal``).
    """
    if len(layout.goal_candidates) < 2 or not random_goal:
        return (f"maze {layout.name!r} has a single goal location in this task (the figure is for mazes with "
                "several, like the I-maze)")
    if not episodes or episodes[0].cell_state is None:
        return "the agent has no LSTM (FF A3C): no cell activations"
    goals = {e.goal_cell for e in episodes}
    if len(goals) < 2:
        return f"all {len(episodes)} test episodes drew the same goal; run more episodes"
    return None


def embed_cells(episodes: list[Episode], *, points: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """2-D t-SNE embedding of up to ``points`` steps' c_t (evenly subsampled) and the goal cell of each."""
    from sklearn.manifold import TSNE

    cells = np.concatenate([e.cell_state for e in episodes])
    goals = np.concatenate([np.full(len(e), e.goal_cell) for e in episodes])
    idx = np.unique(np.linspace(0, len(cells) - 1, min(points, len(cells))).round().astype(int))
    perplexity = min(30.0, max(2.0, (len(idx) - 1) / 3))
    xy = TSNE(n_components=2, perplexity=perplexity, init="pca", random_state=seed).fit_transform(cells[idx])
    return xy, goals[idx]


def save_tsne(path: str | Path, layout: Layout, episodes: list[Episode], *, points: int, seed: int,
              title: str) -> Path:
    """The embedding, one colour per goal location (named by its square)."""
    from navrl.evaluate.figures import DPI, figure_size, save_png

    xy, goals = embed_cells(episodes, points=points, seed=seed)
    fig = Figure(figsize=figure_size("tsne", layout), dpi=DPI)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0.06, 0.06, 0.9, 0.84))
    cmap = matplotlib.colormaps["tab10"]
    for k, goal in enumerate(sorted(set(goals.tolist()))):
        row, col = layout.square_of(goal)
        sel = goals == goal
        ax.scatter(xy[sel, 0], xy[sel, 1], s=6, color=cmap(k % 10), alpha=0.7,
                   label=f"goal at row {row}, col {col} ({int(sel.sum())} steps)")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.legend(loc="best", fontsize=8, markerscale=2.5, frameon=True)
    ax.set_title(title, fontsize=10)
    return save_png(fig, path)
