"""The lab record's index and records: one per results directory, built from its ``experiment.yaml``.

``python benchmarks/experiments.py [--check]`` reads ``experiment.yaml`` in every
directory of ``benchmarks/results/learning/`` and rewrites the index and the records of
``docs/experiments.md`` (the part between its two ``index`` markers; the rest of the
file is kept as written). ``--check`` writes nothing and exits 1 if a directory lacks
its file, a file lacks a key, or the committed index is not what this command builds.

An ``experiment.yaml`` holds:

- ``date``: when the runs were made (YYYY-MM-DD);
- ``world``: ``dmlab`` (DeepMind Lab's scale: 1-unit cells, thin walls, 3.2 cells/s) or
  ``earlier`` (the thick-walled world before 2026-12-21, whose scores are on another scale);
- ``question``: what the directory was made to find out;
- ``changes``: what differs from the defaults of its day;
- ``command``: the command that rebuilds it (``compare``, optional: the one that compares it);
- ``seeds`` (a list) and ``budget`` (agent steps per run, a sentence);
- ``verdict``: the answer in a sentence or two (``superseded`` by a fixed bug says so here).
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "learning"
DOC = ROOT / "docs" / "experiments.md"
KEYS = ("date", "world", "question", "changes", "command", "seeds", "budget", "verdict")
OPTIONAL = ("compare",)
WORLDS = {"dmlab": "DeepMind Lab's scale", "earlier": "earlier (thick walls)"}
START, END = "<!-- index: built by `python benchmarks/experiments.py`; do not edit by hand -->", "<!-- index end -->"


def load(directory: Path) -> dict:
    """One directory's ``experiment.yaml``, checked: every key present, no unknown key, values of the right kind."""
    path = directory / "experiment.yaml"
    if not path.is_file():
        raise ValueError(f"{directory.name}: no experiment.yaml (write one with the keys {', '.join(KEYS)})")
    try:
        meta = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{path}: not valid YAML ({error}); quote a value that holds ': '") from error
    if not isinstance(meta, dict):
        raise ValueError(f"{path}: expected a mapping of {', '.join(KEYS)}, got {type(meta).__name__}")
    missing = [k for k in KEYS if meta.get(k) in (None, "")]
    unknown = sorted(set(meta) - set(KEYS) - set(OPTIONAL))
    if missing or unknown:
        raise ValueError(f"{path}: missing {missing or 'nothing'}, unknown {unknown or 'nothing'} "
                         f"(the keys are {', '.join(KEYS)}, optionally {', '.join(OPTIONAL)})")
    if meta["world"] not in WORLDS:
        raise ValueError(f"{path}: world is {meta['world']!r}; use one of {sorted(WORLDS)}")
    if not (isinstance(meta["seeds"], list) and all(isinstance(s, int) for s in meta["seeds"])):
        raise ValueError(f"{path}: seeds is {meta['seeds']!r}; write a list of integers such as [0, 1]")
    meta["date"] = str(meta["date"])  # YAML reads an unquoted date as a date
    return meta


def directories(results: Path = RESULTS) -> list[Path]:
    return sorted(p for p in results.iterdir() if p.is_dir())


def _cell(text: object) -> str:
    return " ".join(str(text).split()).replace("|", "\\|")


def link(directory: Path, doc: Path = DOC, text: str | None = None) -> str:
    """A markdown link to a results directory from the folder of ``doc`` (its text: the directory's name)."""
    label = text or f"`{directory.name}`"
    return f"[{label}]({Path(os.path.relpath(directory, doc.parent)).as_posix()}/)"


def anchor(name: str) -> str:
    """The fragment GitHub gives the heading `` `name` `` (lower case; punctuation but ``-`` and ``_`` dropped)."""
    return re.sub(r"[^\w\- ]", "", name.lower()).replace(" ", "-")


def answer(verdict: str) -> str:
    """The verdict's first sentence: the answer, without the measurements that follow it."""
    return re.split(r"(?<=[.!?])\s+(?=[A-Z])", _cell(verdict), maxsplit=1)[0]


def index(results: Path = RESULTS) -> str:
    """The index (one row per directory: its question and answer), then each directory's whole record.

    Newest first, then by name.
    """
    rows = [(d, load(d)) for d in directories(results)]
    rows.sort(key=lambda row: (-int(row[1]["date"].replace("-", "")), row[0].name))
    lines = ["", "", "| record | date | world | question | answer |", "|---|---|---|---|---|"]
    for directory, meta in rows:
        lines.append(f"| [`{directory.name}`](#{anchor(directory.name)}) | {meta['date']} | {WORLDS[meta['world']]} "
                     f"| {_cell(meta['question'])} | {answer(meta['verdict'])} |")
    lines += ["", "## Records", "",
              "Each results directory's `experiment.yaml`, as written: what was asked, what differs from the "
              "defaults of its day, the command that rebuilds it, and the verdict in full."]
    for directory, meta in rows:
        seeds = ", ".join(str(s) for s in meta["seeds"])
        lines += ["", f"### `{directory.name}`", "",
                  f"{link(directory, text='results')} · {meta['date']} · "
                  f"{WORLDS[meta['world']]} · seeds {seeds} · {_cell(meta['budget'])}", "",
                  f"- **Question.** {_cell(meta['question'])}",
                  f"- **Changes.** {_cell(meta['changes'])}",
                  f"- **Command.** `{_cell(meta['command'])}`"]
        if "compare" in meta:
            lines.append(f"- **Compare.** `{_cell(meta['compare'])}`")
        lines.append(f"- **Verdict.** {_cell(meta['verdict'])}")
    return "\n".join([*lines, "", ""])


def splice(text: str, body: str, *, start: str = START, end: str = END, name: Path = DOC) -> str:
    """``text`` with what lies between its ``start`` and ``end`` markers replaced by ``body``."""
    if start not in text or end not in text:
        raise ValueError(f"{name} lacks its markers; put these two lines where the built part goes:\n{start}\n{end}")
    head, rest = text.split(start, 1)
    return head + start + body + end + rest.split(end, 1)[1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if the index is stale")
    args = parser.parse_args(argv)
    try:
        text = DOC.read_text()
        new = splice(text, index())
    except ValueError as error:
        print(error, file=sys.stderr)
        return 1
    if args.check:
        if new != text:
            print(f"{DOC} is stale: run `python benchmarks/experiments.py`", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(new)
    print(f"wrote {DOC} ({len(directories())} directories)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
