"""The ASCII maze format: parsing, validation and grid <-> world helpers.

A layout file is, in order: comment lines (starting with ``;``), metadata lines
(``@key value``), the entity grid, and optionally a blank line followed by a
variations grid of the same shape. How characters lie in the world (in cells, DeepMind
Lab's 100 units) is ``navrl.envs.geometry``'s: in cell notation (the default for a
layout of odd size) cells are the characters on odd rows and columns and the
characters between them thin walls or openings of no length; ``@square_size S`` makes
every character an ``S x S`` square instead, walls solid (a layout of even size is
squares of 1 cell unless it says otherwise).

Entity grid characters:

=====  ==========================================================
``#``  wall (``*`` is accepted too, as in DeepMind Lab and labmaze)
``.``  floor (a space is accepted too)
``P``  spawn square
``G``  goal square (the static goal; also a random-goal candidate)
``g``  random-goal candidate only (floor in the static variant)
``A``  apple, +1          ``S``  strawberry, +2
``L``  lemon, -1          ``M``  melon, +10, respawns and refills the level
``m``  a wall square with a melon floating above it (seen, never reached)
``1``-``9``  wall square carrying a coloured cue panel (colour 1-9)
=====  ==========================================================

Variations grid: ``.`` for the default region, ``A``-``Z`` for named regions
(walls and floor of a region share a colour theme). Without it, regions are a
coarse 3 x 3 tiling of the maze, so views still tell parts of the maze apart.

Metadata keys: ``@square_size S`` (squares notation, ``S`` cells a side),
``@position_grid RxC`` (the position-decoding grid; default the
maze-cell grid of an odd-sized DeepMind-Lab layout, else one class per square),
``@episode_steps N`` (env steps at 60 Hz), ``@refill_on_respawn yes|no`` (restore
eaten fruit when the agent respawns), ``@respawn_when_cleared yes|no`` (respawn and
refill once every positive fruit is eaten; a goal is then optional),
``@redraw_fruit yes|no`` (whether a random-goal episode also redraws the fruit over
the free floor, the default, or keeps it where the layout puts it, as the I-maze's
apples along its corridor).
"""

from __future__ import annotations

import dataclasses
import functools
from collections import deque
from pathlib import Path

import numpy as np

from navrl.envs.geometry import Geometry

WALL_CHARS = frozenset("#*m123456789")
FLOOR_CHARS = frozenset(". PGgALSM")
FRUIT_KINDS = {"A": "apple", "S": "strawberry", "L": "lemon", "M": "melon"}
_CHARS = WALL_CHARS | FLOOR_CHARS
_BOOL = {"yes": True, "true": True, "1": True, "no": False, "false": False, "0": False}


class LayoutError(ValueError):
    """A layout that cannot be used; the message names file, line, column and the fix."""


# eq=False: the generated __eq__ would compare the ``regions`` array with ``==`` and
# raise, and __hash__ would fail on it; layouts compare and hash by identity.
@dataclasses.dataclass(frozen=True, eq=False)
class Layout:
    """A parsed, validated maze layout.

    Characters ("squares") are addressed ``(row, col)`` with row 0 the top line of the
    file. World coordinates are in cells (``geometry``): ``x`` grows with the column and
    ``y`` upwards, so a top-down view with +y up reads like the file.
    """

    name: str
    rows: tuple[str, ...]
    regions: np.ndarray  # int (n_rows, n_cols): region id of every square
    position_grid: tuple[int, int]
    episode_steps: int | None = None
    refill_on_respawn: bool = False
    respawn_when_cleared: bool = False
    redraw_fruit: bool = True
    square_size: float | None = None  # None: cell notation
    source: str = "<string>"

    @functools.cached_property
    def geometry(self) -> Geometry:
        """Where every character lies in the world (``navrl.envs.geometry``)."""
        return Geometry.of(self.shape, self.square_size)

    @property
    def extent(self) -> tuple[float, float]:
        """``(width, height)`` of the world in cells."""
        return self.geometry.extent

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.rows), len(self.rows[0])

    @property
    def walls(self) -> np.ndarray:
        return np.array([[ch in WALL_CHARS for ch in row] for row in self.rows])

    def squares(self, chars: str) -> list[tuple[int, int]]:
        """Every ``(row, col)`` whose character is one of ``chars``, in reading order."""
        return [(r, c) for r, row in enumerate(self.rows) for c, ch in enumerate(row) if ch in chars]

    @property
    def spawns(self) -> list[tuple[int, int]]:
        return self.squares("P")

    @property
    def goals(self) -> list[tuple[int, int]]:
        return self.squares("G")

    @property
    def goal_candidates(self) -> list[tuple[int, int]]:
        return self.squares("Gg")

    @property
    def fruit(self) -> list[tuple[int, int, str]]:
        return [(r, c, FRUIT_KINDS[self.rows[r][c]]) for r, c in self.squares("ALSM")]

    @property
    def floor(self) -> list[tuple[int, int]]:
        return self.squares("".join(FLOOR_CHARS))

    @property
    def cues(self) -> list[tuple[int, int, int]]:
        return [(r, c, int(self.rows[r][c])) for r, c in self.squares("123456789")]

    @property
    def decor_melons(self) -> list[tuple[int, int]]:
        return self.squares("m")

    def cell_index(self, row: int, col: int) -> int:
        return row * self.shape[1] + col

    def square_of(self, index):
        """``(row, col)`` of a ``cell_index`` (element-wise for an integer array), its inverse."""
        return divmod(index, self.shape[1])

    def to_world(self, row: float, col: float) -> tuple[float, float]:
        """Centre of square ``(row, col)`` in world coordinates (cells)."""
        return self.geometry.centre(row, col)

    def to_square(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` whose floor holds world point ``(x, y)`` (clamped to the grid)."""
        return self.geometry.square_at(x, y)

    def position_class(self, x: float, y: float) -> int:
        """Index of ``(x, y)`` on the ``position_grid`` laid over the whole world extent."""
        width, height = self.extent
        g_rows, g_cols = self.position_grid
        gr = min(max(int((height - y) / height * g_rows), 0), g_rows - 1)
        gc = min(max(int(x / width * g_cols), 0), g_cols - 1)
        return gr * g_cols + gc

    def reachable_from(self, start: tuple[int, int]) -> np.ndarray:
        """Bool map of the squares reachable from ``start`` through 4-connected floor."""
        walls = self.walls
        seen = np.zeros_like(walls)
        seen[start] = True
        queue = deque([start])
        while queue:
            r, c = queue.popleft()
            for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
                if not walls[nr, nc] and not seen[nr, nc]:
                    seen[nr, nc] = True
                    queue.append((nr, nc))
        return seen

    def __str__(self) -> str:
        return "\n".join(self.rows)


def load_layout(path: str | Path) -> Layout:
    """Read and validate a layout file (see the module docstring for the format)."""
    path = Path(path)
    if not path.is_file():
        raise LayoutError(f"{path}: no such layout file; pass a registered maze name or an existing path")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise LayoutError(f"{path}: not a UTF-8 text file ({err}); a layout is plain ASCII") from err
    return parse_layout(text, name=path.stem, source=str(path))


def parse_layout(text: str, *, name: str = "layout", source: str = "<string>") -> Layout:
    """Parse layout ``text``; errors name ``source``, line and column and what to change."""
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")

    def fail(line: int, col: int | None, message: str) -> LayoutError:
        where = f"{source}:{line}" + (f":{col}" if col is not None else "")
        return LayoutError(f"{where}: {message}")

    meta: dict[str, tuple[int, str]] = {}
    i = 0
    while i < len(lines) and (lines[i].startswith(";") or lines[i].startswith("@") or not lines[i].strip()):
        if lines[i].startswith("@"):
            key, _, value = lines[i][1:].partition(" ")
            meta[key.strip()] = (i + 1, value.strip())
        i += 1
    first_row = i
    grid: list[str] = []
    while i < len(lines) and lines[i].strip():
        grid.append(lines[i])
        i += 1
    while i < len(lines) and not lines[i].strip():
        i += 1
    var_first = i
    variations: list[str] = []
    while i < len(lines) and lines[i].strip():
        variations.append(lines[i])
        i += 1
    extra = next((j for j in range(i, len(lines)) if lines[j].strip()), None)
    if extra is not None:
        raise fail(extra + 1, None, "unexpected text after the variations grid; a layout has at most two grids")
    if not grid:
        raise fail(first_row + 1, None, "no maze grid found; write the maze as rows of characters after the header")

    width = len(grid[0])
    for r, row in enumerate(grid):
        if len(row) != width:
            raise fail(first_row + r + 1, min(len(row), width) + 1,
                       f"ragged rows: this row has {len(row)} characters, the first has {width}; "
                       "pad every row to the same width with walls")
        for c, ch in enumerate(row):
            if ch not in _CHARS:
                raise fail(first_row + r + 1, c + 1,
                           f"unknown character {ch!r}; use one of {''.join(sorted(_CHARS))!r} "
                           "(see the format in navrl/envs/layout.py)")
    n_rows = len(grid)
    if n_rows < 3 or width < 3:
        raise fail(first_row + 1, None, f"maze is {n_rows} x {width}; it needs at least 3 x 3 with walls around")
    for r, row in enumerate(grid):
        for c, ch in enumerate(row):
            on_border = r in (0, n_rows - 1) or c in (0, width - 1)
            if on_border and ch not in WALL_CHARS:
                raise fail(first_row + r + 1, c + 1,
                           f"open border: {ch!r} on the outer edge; the maze must be closed by walls")
    norm_rows = tuple(row.replace("*", "#").replace(" ", ".") for row in grid)

    regions = _parse_variations(variations, (n_rows, width), var_first, fail)
    options = _parse_meta(meta, (n_rows, width), fail)
    layout = Layout(name=name, rows=norm_rows, regions=regions, source=source, **options)

    if layout.square_size is None:
        for r, c, colour in layout.cues:
            if r % 2 == 0 and c % 2 == 0:
                raise fail(first_row + r + 1, c + 1,
                           f"cue {colour} on a corner (even row and column) of a cell layout: a corner post "
                           "has no face for its panel; put the cue on a wall between two cells")
    spawns = layout.spawns
    if not spawns:
        raise fail(first_row + 1, None, "no spawn square; mark at least one floor square with 'P'")
    candidates = layout.goal_candidates
    if not candidates and not layout.respawn_when_cleared:
        raise fail(first_row + 1, None,
                   "no goal candidate; mark the goal with 'G' (or candidates with 'g'), "
                   "or declare '@respawn_when_cleared yes' for a goal-less foraging task")
    reach = layout.reachable_from(spawns[0])
    for r, c in spawns + candidates:
        if not reach[r, c]:
            sr, sc = spawns[0]
            what = "spawn" if grid[r][c] == "P" else "goal"
            raise fail(first_row + r + 1, c + 1,
                       f"{what} square is unreachable from the spawn at line {first_row + sr + 1}, "
                       f"column {sc + 1}; open a path or remove the marker")
    return layout


def _parse_variations(variations: list[str], shape: tuple[int, int], first: int, fail) -> np.ndarray:
    n_rows, n_cols = shape
    if not variations:
        # A coarse 3 x 3 tiling: distinct colour themes per part of the maze.
        rr = np.minimum(np.arange(n_rows) * 3 // n_rows, 2)
        cc = np.minimum(np.arange(n_cols) * 3 // n_cols, 2)
        return (rr[:, None] * 3 + cc[None, :]).astype(np.int64)
    if len(variations) != n_rows:
        raise fail(first + 1, None,
                   f"variations grid has {len(variations)} rows, the maze has {n_rows}; give both the same shape")
    regions = np.zeros(shape, dtype=np.int64)
    for r, row in enumerate(variations):
        if len(row) != n_cols:
            raise fail(first + r + 1, min(len(row), n_cols) + 1,
                       f"ragged variations row: {len(row)} characters, the maze has {n_cols}")
        for c, ch in enumerate(row):
            if ch == ".":
                regions[r, c] = 0
            elif "A" <= ch <= "Z":
                regions[r, c] = ord(ch) - ord("A") + 1
            else:
                raise fail(first + r + 1, c + 1,
                           f"unknown variation {ch!r}; use '.' or a letter A-Z")
    return regions


def _parse_meta(meta: dict[str, tuple[int, str]], shape: tuple[int, int], fail) -> dict:
    n_rows, n_cols = shape
    cells = bool(n_rows % 2 and n_cols % 2) and "square_size" not in meta
    # Cell notation: the cells are the position classes; squares: one class per square.
    grid = ((n_rows - 1) // 2, (n_cols - 1) // 2) if cells else shape
    options: dict = {"position_grid": grid, "square_size": None if cells else 1.0}
    for key, (line, value) in meta.items():
        if key == "square_size":
            try:
                size = float(value)
            except ValueError:
                size = -1.0
            if not 0 < size < 1e3:
                raise fail(line, None, f"@square_size {value!r}: the side of a square in cells, a positive "
                                       "number (e.g. 1; DeepMind Lab's cell is 100 units)")
            options["square_size"] = size
        elif key == "position_grid":
            parts = value.lower().split("x")
            if len(parts) != 2 or not all(p.strip().isdigit() and int(p) > 0 for p in parts):
                raise fail(line, None, f"@position_grid {value!r}: write it as ROWSxCOLS, e.g. 5x10")
            options["position_grid"] = (int(parts[0]), int(parts[1]))
        elif key == "episode_steps":
            if not value.isdigit() or int(value) <= 0:
                raise fail(line, None, f"@episode_steps {value!r}: a positive integer of env steps (60 per second)")
            options["episode_steps"] = int(value)
        elif key in ("refill_on_respawn", "respawn_when_cleared", "redraw_fruit"):
            if value.lower() not in _BOOL:
                raise fail(line, None, f"@{key} {value!r}: write yes or no")
            options[key] = _BOOL[value.lower()]
        else:
            raise fail(line, None,
                       f"unknown metadata key @{key}; known: @square_size, @position_grid, @episode_steps, "
                       "@refill_on_respawn, @respawn_when_cleared, @redraw_fruit")
    return options
