"""What navrl reproduces, built from the results: ``docs/results.md`` and the README's results table.

``python benchmarks/results_doc.py [--check]`` reads the results directories that
``benchmarks/results/tables.yaml`` names per maze (each a ``benchmarks/learning.py``
output: ``learning.json``, its run directories, their ``eval.json``), and writes

- ``docs/results.md``: the protocol of each maze, the paper's Table 1 and Table 2 with
  the paper's value beside each of ours, one learning-curve figure per maze
  (``docs/images/results/curves_<maze>.png``) and the commands that rebuild them;
- the README's results table, between its two ``results`` markers.

``--check`` writes nothing and exits 1 when either file is not what this command builds
(the figures are not compared). No number in either file is typed by hand.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml
from experiments import link, load, splice

from navrl.report.beside import cell, maze_name, table1_beside_markdown, table2_beside_markdown
from navrl.report.figures import maze_slug, save_figures
from navrl.report.groups import group_runs
from navrl.report.names import paper_name
from navrl.report.paper import BUDGET_STEPS, MAZES, TABLE1, paper_auc
from navrl.report.runs import load_runs
from navrl.report.tables import markdown_table, table1_rows, table2_rows

ROOT = Path(__file__).resolve().parents[1]
MANIFEST = ROOT / "benchmarks" / "results" / "tables.yaml"
RESULTS = ROOT / "benchmarks" / "results" / "learning"
DOC = ROOT / "docs" / "results.md"
FIGURES = ROOT / "docs" / "images" / "results"
README = ROOT / "README.md"
START = "<!-- results: built by `python benchmarks/results_doc.py`; do not edit by hand -->"
END = "<!-- results end -->"
#: Overrides that every run of a directory states anyway (maze, budget) or that only name the run.
_IMPLIED = ("maze=", "trainer.total_steps=", "seed=", "agent=", "progress=")


def manifest(path: Path = MANIFEST) -> dict[str, dict[Path, dict]]:
    """maze -> {results directory: its ``learning.json``}, checked: each has one, of that maze."""
    data = yaml.safe_load(path.read_text())
    if not isinstance(data, dict) or not all(isinstance(v, list) for v in data.values()):
        raise ValueError(f"{path}: expected 'maze: [results directory, ...]' lines, got {data!r}")
    out: dict[str, dict[Path, dict]] = {}
    for maze, names in data.items():
        out[maze] = {}
        for d in (RESULTS / n for n in names):
            if not (d / "learning.json").is_file():
                raise ValueError(f"{path}: {maze} names {d.name}, which has no learning.json "
                                 f"(run benchmarks/learning.py --out {d.relative_to(ROOT)} first)")
            out[maze][d] = json.loads((d / "learning.json").read_text())
            if out[maze][d]["maze"] != maze:
                raise ValueError(f"{path}: {d.name} holds runs of {out[maze][d]['maze']}, listed under {maze}")
    return out


def _configuration(runs: list[dict]) -> str:
    """The overrides of a maze's runs: once when every agent shares them, else common part and each agent's own."""
    per_agent: dict[str, list[str]] = {}
    for r in runs:
        own = per_agent.setdefault(r["agent"], [])
        own += [o for o in r["overrides"] if not o.startswith(_IMPLIED) and o not in own]
    clip = any(o.startswith("agent.options.reward_clip") for own in per_agent.values() for o in own)
    per_agent = {a: [o for o in own if not o.startswith("agent.options.reward_clip")] for a, own in per_agent.items()}
    common = [o for o in next(iter(per_agent.values()), []) if all(o in own for own in per_agent.values())]
    text = " ".join(f"`{o}`" for o in common) or "the defaults"
    extra: dict[tuple[str, ...], list[str]] = {}  # agents with the same own overrides, named together
    for a, own in sorted(per_agent.items()):
        extra.setdefault(tuple(o for o in own if o not in common), []).append(paper_name(a))
    if any(own for own in extra):  # some agent has overrides of its own
        text += "; " + "; ".join(" and ".join(agents) + ": " + (" ".join(f"`{o}`" for o in own) or "nothing more")
                                 for own, agents in extra.items())
    return text + (" (the * agents: `agent.options.reward_clip=true`)" if clip else "")


def _protocol(mazes: dict[str, dict[Path, dict]]) -> str:
    rows = []
    for maze, results in mazes.items():
        dirs, data = list(results), list(results.values())
        runs = [r for d in data for r in d["runs"]]
        seeds = {}
        for r in runs:
            seeds.setdefault(r["agent"], set()).add(r["seed"])
        who = ", ".join(f"{paper_name(a)} x {len(s)}" for a, s in sorted(seeds.items()))
        steps = sorted({d["steps"] for d in data})
        links = ", ".join(link(d, DOC) for d in dirs)
        name = maze_name(maze) + (f" (`{maze}`)" if maze_name(maze) != maze else "")
        rows.append([name, who, " / ".join(f"{s:,}" for s in steps),
                     _configuration(runs), f"{data[0]['random_return']:.2f}", f"{data[0]['scripted_return']:.1f}",
                     links])
    return markdown_table(["Maze", "Runs (agent x seeds)", "Agent steps a run", "Configuration", "Random",
                           "Scripted", "Results"], rows)


def _seeds(groups) -> str:
    """``1 seed``, ``2 seeds`` or, where the agents of a maze ran different numbers, ``2-3 seeds``."""
    counts = sorted({len(g.ranked) for g in groups})  # the ranked runs: those the means count
    span = f"{counts[0]}" if len(counts) == 1 else f"{counts[0]}-{counts[-1]}"
    return f"{span} seed{'s' if counts[-1] > 1 else ''}"


def _readme_table(mazes: dict[str, dict[Path, dict]], groups, k: int) -> str:
    rows = []
    for maze, results in mazes.items():
        data = list(results.values())
        scripted = data[0]["scripted_return"]
        mine = sorted((g for g in groups if g.maze == maze), key=lambda g: -g.mean_auc(k))
        aucs = " > ".join(cell(f"{paper_name(g.agent)} {g.mean_auc(k):.1f}",
                               None if paper_auc(maze, g.agent) is None else f"{paper_auc(maze, g.agent):.1f}")
                          for g in mine)
        best = mine[0]
        paper = TABLE1.get((maze, best.agent))
        final = best.mean_score(k)
        name = maze_name(maze) if maze in MAZES else f"{maze} (ours; not in the paper)"
        rows.append([name, aucs,
                     cell(f"{final:.1f}", None if paper is None else f"{paper.score:.0f}"),
                     f"{100 * final / scripted:.0f} %",
                     f"{_seeds(mine)} x {max(d['steps'] for d in data) / 1e6:g}M agent steps"])
    return markdown_table(["Maze", "Mean AUC per agent, highest first (paper's)",
                           "Final score of the first agent (paper's)", "Its % of scripted", "Budget"], rows)


def build(mazes: dict[str, dict[Path, dict]], *, figures: Path | None = None) -> tuple[str, str]:
    """``(docs/results.md, the README's table)``; writes the figures into ``figures`` when given."""
    order = {m: i for i, m in enumerate(mazes)}
    runs = load_runs([d for dirs in mazes.values() for d in dirs], finished_only=True)  # a run going on is not a result yet
    groups = sorted(group_runs(runs), key=lambda g: (order[g.maze], g.agent))
    k = max((g.runs for g in groups), default=1)  # every run of a group: its seeds, one configuration
    rows1 = table1_rows(groups, k=k)
    agents, rows2 = table2_rows(groups, k=k)
    rows2.sort(key=lambda r: order[r["maze"]])
    if figures is not None:
        figures.mkdir(parents=True, exist_ok=True)
        save_figures(groups, figures, k=k, formats=("png",), kinds=("curves",))
    commands = [f"- {link(d, DOC)}: `{load(d)['command']}`" for results in mazes.values() for d in results]
    figure_lines = [f"![{maze_name(m)}: learning curves, the mean of every run (thick) and each run (thin)]"
                    f"(images/results/curves_{maze_slug(m)}.png)\n" for m in mazes]
    doc = "\n".join([
        "# Results: the paper's tables on navrl",
        "",
        "Built by `python benchmarks/results_doc.py` from the results directories that "
        "`benchmarks/results/tables.yaml` names; do not edit by hand. Every run is on DeepMind Lab's "
        "scale (1-unit cells, thin walls, 3.2 cells/s; docs/envs.md). In each cell, ours and, in "
        "parentheses, the paper's (Mirowski et al., 2017, Tables 1 and 2). Ours: the mean of every run of "
        "one configuration (seeds), at most 3M agent steps each, on 2 CPU cores; the paper's: the mean of "
        f"the top 5 of 64 hyperparameter samples, up to {BUDGET_STEPS / 1e6:.0f}M agent steps. AUC and "
        "Score are over each run's whole learning curve (docs/training.md, \"Learning curve and AUC\"), so "
        "they compare with the paper's only in kind. The test columns are the highest-AUC run's "
        "`navrl-eval episodes=100` (the next run's where the best has none, as a note under Table 1 "
        "says); a dash is a value not measured yet.",
        "",
        "## Protocol",
        "",
        _protocol(mazes),
        "Random and Scripted: mean return per episode of uniform-random actions and of the shortest-path "
        "controller, measured in each results directory.",
        "",
        "## Table 1",
        "",
        table1_beside_markdown(rows1),
        "## Table 2: AUC",
        "",
        table2_beside_markdown(agents, rows2),
        "## Learning curves",
        "",
        *figure_lines,
        "## Rebuild",
        "",
        "Each results directory, then these tables and figures (`python benchmarks/results_doc.py`). "
        "Every run here started from PyTorch's default initialisation, and `trainer=batched`'s entropy "
        "bonus was 1e-2 (since 2026-12-25: `orthogonal` and 3e-2, docs/training.md): to repeat a command, "
        "add `agent.options.init=torch` and, where it leaves the bonus at the trainer's, `loss.entropy_coeff=1e-2`.",
        "",
        *commands,
        "",
    ])
    return doc, _readme_table(mazes, groups, k)


def splice_readme(text: str, table: str) -> str:
    """The README with the part between its markers replaced by ``table``."""
    return splice(text, "\n" + table, start=START, end=END, name=README)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a file is stale")
    args = parser.parse_args(argv)
    try:
        mazes = manifest()
        doc, table = build(mazes, figures=None if args.check else FIGURES)
        readme_old = README.read_text()
        readme = splice_readme(readme_old, table)
    except ValueError as error:
        print(error, file=sys.stderr)
        return 1
    if args.check:
        stale = [str(p) for p, new in ((DOC, doc), (README, readme)) if not p.is_file() or p.read_text() != new]
        if stale:
            print(f"stale: {', '.join(stale)}; run `python benchmarks/results_doc.py`", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(doc)
    README.write_text(readme)
    print(f"wrote {DOC}, the table of {README} and the figures in {FIGURES}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
