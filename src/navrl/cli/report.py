"""``navrl-report``: figures and tables of the paper from a tree of run directories (SPEC section 6).

    navrl-report multirun/tiny --out reports/tiny
    navrl-report multirun/ runs/ --human static_small=110 --horizon 1000000

See docs/sweeps.md for what it writes and how curves of different lengths are aligned.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

log = logging.getLogger("navrl.report")


def _human(text: str) -> tuple[str, float | Path]:
    """``MAZE=SCORE`` (a number typed in) or ``MAZE=PATH`` (navrl-play recordings)."""
    maze, sep, value = text.partition("=")
    if not sep or not maze or not value:
        raise argparse.ArgumentTypeError(f"--human takes MAZE=SCORE (e.g. static_small=110) or MAZE=PATH of "
                                         f"navrl-play recordings, got {text!r}")
    try:
        return maze, float(value)
    except ValueError:
        return maze, Path(value)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="navrl-report",
        description="Learning curves (mean of the top k runs by AUC and those runs), the sorted AUC of all "
                    "replicas, and the paper's Table 1 and Table 2 as Markdown and CSV, from every navrl-train "
                    "run directory under the given roots.",
    )
    parser.add_argument("roots", nargs="+", type=Path, help="directories holding runs (sweeps, hand-made runs)")
    parser.add_argument("--out", type=Path, default=Path("report"), help="output directory (default: report)")
    parser.add_argument("--top", type=int, default=5, help="top runs by AUC averaged per agent x maze (default 5)")
    parser.add_argument("--horizon", type=int, default=None,
                        help="cut every curve at this many agent steps; AUC and score over that span")
    parser.add_argument("--human", type=_human, action="append", default=[], metavar="MAZE=SCORE|PATH",
                        help="human reference of a maze for Table 1's %% Human: a score, or navrl-play "
                             "recordings (a file or folder) whose complete episodes give it (repeatable)")
    parser.add_argument("--human-dir", type=Path, default=Path("runs/human"),
                        help="navrl-play recordings for every maze without --human (default runs/human; "
                             "skipped when missing)")
    parser.add_argument("--takeoff-factor", type=float, default=5.0,
                        help="runs.csv's takeoff_steps: the first agent step at which the curve's 50k-step "
                             "trailing mean reaches this multiple of the maze's random score (default 5)")
    parser.add_argument("--finished-only", action="store_true", help="leave out runs still in progress")
    parser.add_argument("--formats", nargs="+", default=["png", "svg"], choices=("png", "svg", "pdf"),
                        help="figure formats (default: png svg)")
    return parser


def main(argv: list[str] | None = None) -> None:
    """The ``navrl-report`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.top < 1:
        parser.error(f"--top must be at least 1, got {args.top}")
    if args.horizon is not None and args.horizon < 1:
        parser.error(f"--horizon must be a positive number of agent steps, got {args.horizon}")
    if not args.takeoff_factor > 0:
        parser.error(f"--takeoff-factor must be a positive multiple of the random score, got {args.takeoff_factor}")
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(levelname)s: %(message)s")

    from navrl.report import NoRunsError, make_report  # after argument errors: they stay instant

    try:
        human = human_scores(dict(args.human), args.human_dir)
    except (ValueError, FileNotFoundError) as err:
        parser.error(str(err))
    try:
        report = make_report(args.roots, args.out, k=args.top, horizon=args.horizon, human=human,
                             finished_only=args.finished_only, formats=args.formats,
                             takeoff_factor=args.takeoff_factor)
    except NoRunsError as err:
        parser.exit(2, f"navrl-report: error: {err}\n")
    sys.stdout.write(report.markdown)
    sys.stdout.write(f"\nnavrl-report: wrote {len(report.files)} files to {args.out}\n")


def human_scores(given: dict[str, float | Path], folder: Path | None) -> dict[str, float]:
    """Scores per maze: every maze recorded under ``folder`` (when it exists), then ``--human`` on top."""
    from navrl.play.record import human_reference, human_references

    recorded = human_references(folder) if folder is not None and folder.exists() else {}
    for maze, value in given.items():
        if isinstance(value, Path):
            recorded[maze] = human_reference(value, maze)
            if recorded[maze] is None:
                raise ValueError(f"--human {maze}={value}: no complete navrl-play episode on {maze} there")
    for maze, ref in recorded.items():
        log.info("human reference on %s: %.2f over %d episodes", maze, ref["score"], ref["episodes"])
    scores = {maze: ref["score"] for maze, ref in recorded.items()}
    scores.update({maze: value for maze, value in given.items() if not isinstance(value, Path)})
    return scores


if __name__ == "__main__":
    main()
