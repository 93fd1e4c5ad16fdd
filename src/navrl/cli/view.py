"""``navrl-view``: a maze's map, a strip of first-person frames, and a tour video."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from navrl.envs.registry import PROCEDURAL, maze_names

log = logging.getLogger("navrl.view")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="navrl-view",
        description="Draw a maze: top-down map.png, a strip.png of first-person frames with their depth "
                    "classes, and a tour video (first-person view beside the map).",
    )
    parser.add_argument("maze", help=f"a registered maze ({', '.join(maze_names())}) or a layout file path")
    parser.add_argument("--out", type=Path, default=None, help="output directory (default: view/<maze>)")
    parser.add_argument("--tour", choices=("random", "scripted"), default="random",
                        help="random: sticky random actions; scripted: the shortest-path controller")
    parser.add_argument("--steps", type=int, default=300, help="agent steps of the tour (default 300)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the env and the random tour")
    parser.add_argument("--width", type=int, default=84, help="first-person view width in pixels")
    parser.add_argument("--height", type=int, default=84, help="first-person view height in pixels")
    parser.add_argument("--format", choices=("mp4", "gif"), default="mp4", help="video format")
    parser.add_argument("--frames", type=int, default=8, help="frames in strip.png")
    parser.add_argument("--size", type=int, nargs=2, metavar=("ROWS", "COLS"), default=(5, 10),
                        help="maze cells of a procedural maze")
    parser.add_argument("--layout-seed", type=int, default=0, help="labmaze seed of a procedural maze")
    return parser


def main(argv: list[str] | None = None) -> None:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.steps < 1:
        parser.error(f"--steps must be at least 1, got {args.steps}")
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")

    # Imported here so that --help and argument errors stay instant.
    import navrl
    from navrl.view.maps import save_map
    from navrl.view.tour import run_tour, save_strip, save_video

    try:
        env = navrl.make_env(args.maze, seed=args.seed, width=args.width, height=args.height,
                             size=tuple(args.size), layout_seed=args.layout_seed, depth_image=True)
    except ValueError as err:  # unknown names and bad layout files (LayoutError) alike
        parser.error(str(err))
    name = f"procedural_{args.size[0]}x{args.size[1]}_s{args.layout_seed}" if args.maze == PROCEDURAL \
        else env.layout.name
    out = args.out if args.out is not None else Path("view") / name
    out.mkdir(parents=True, exist_ok=True)
    try:
        tour = run_tour(env, args.steps, args.tour, seed=args.seed)
    except RuntimeError as err:  # --tour scripted without a controller
        parser.error(str(err))
    log.info("%s: %d-step %s tour, return %g", name, args.steps, args.tour, tour.rewards.sum())
    written = [
        save_map(out / "map.png", env.layout, positions=tour.positions, breaks=tour.breaks,
                 title=f"{name}: {args.tour} tour of {args.steps} steps (seed {args.seed})"),
        save_strip(out / "strip.png", tour, args.frames),
        save_video(out / f"tour.{args.format}", env, tour, fps=60 // env.config.action_repeat),
    ]
    env.close()
    for path in written:
        log.info("wrote %s", path)
    sys.stdout.write(f"navrl-view: wrote {', '.join(str(p) for p in written)}\n")


if __name__ == "__main__":
    main()
