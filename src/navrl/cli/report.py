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


def _human(text: str) -> tuple[str, float]:
    maze, sep, score = text.partition("=")
    try:
        if not sep or not maze:
            raise ValueError
        return maze, float(score)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--human takes MAZE=SCORE (e.g. static_small=110), got {text!r}") from None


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
    parser.add_argument("--human", type=_human, action="append", default=[], metavar="MAZE=SCORE",
                        help="human reference score of a maze, for Table 1's %% Human (repeatable)")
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
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(levelname)s: %(message)s")

    from navrl.report import NoRunsError, make_report  # after argument errors: they stay instant

    try:
        report = make_report(args.roots, args.out, k=args.top, horizon=args.horizon, human=dict(args.human),
                             finished_only=args.finished_only, formats=args.formats)
    except NoRunsError as err:
        parser.exit(2, f"navrl-report: error: {err}\n")
    sys.stdout.write(report.markdown)
    sys.stdout.write(f"\nnavrl-report: wrote {len(report.files)} files to {args.out}\n")


if __name__ == "__main__":
    main()
