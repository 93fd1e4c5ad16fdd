"""``navrl-play``: play a maze yourself, under the agent's rules, and record it as a human reference.

    navrl-play static_small --episodes 5 --no-map      # a reference as the paper's humans played: no map
    navrl-play tiny --seed 3 --out runs/human/tiny/me.json

Keys: W/S or Up/Down forward and backward, A/D or Left/Right look, Q/E (or shift with a
look key) strafe, forward with a look key for forward + look; P pause, M map, Escape
ends the episode early. docs/evaluation.md, "Human references", has the rules and
what the recording holds; ``navrl-eval human=...`` and ``navrl-report --human``
read it.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

log = logging.getLogger("navrl.play")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="navrl-play", description=__doc__.splitlines()[0])
    parser.add_argument("maze", help="a registered maze (e.g. static_small) or a layout file")
    parser.add_argument("--episodes", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0, help="episode k starts from env seed SEED + k")
    parser.add_argument("--out", type=Path, default=None, help="default runs/human/<maze>/<time>.json")
    parser.add_argument("--no-map", action="store_true", help="start with the map hidden (M shows it)")
    parser.add_argument("--scale", type=int, default=6, help="window pixels per agent pixel (84 x 84 view)")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")
    from navrl.play.game import PlayGame

    try:
        game = PlayGame(args.maze, seed=args.seed, episodes=args.episodes, out=args.out,
                        show_map=not args.no_map, scale=args.scale)
    except (ValueError, FileNotFoundError) as err:
        print(f"navrl-play: {err}", file=sys.stderr)
        return 2
    try:
        records = game.run()
    except Exception as err:  # noqa: BLE001 - pygame's display errors name themselves
        if "video" in str(err).lower() or "display" in str(err).lower():
            print(f"navrl-play needs a display ({err}); run it on a desktop, or with a virtual X server "
                  f"(xvfb-run navrl-play ...)", file=sys.stderr)
            return 1
        raise
    for e in records:
        log.info("episode seed %d: score %g, %d goals%s", e.seed, e.score, len(e.goal_times_s),
                 "" if e.complete else " (ended early: not part of the reference)")
    if records:
        print(f"navrl-play: wrote {game.out} ({len(records)} episodes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
