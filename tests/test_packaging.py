"""The wheel ships every module, config and layout, and an installed copy finds them from elsewhere."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _files(folder: Path, pattern: str) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob(pattern)}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    # No build isolation: setuptools and wheel come with the test extras, so this needs no index.
    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(out), str(ROOT)],
        capture_output=True, text=True, cwd=out,
    )
    assert done.returncode == 0, done.stderr
    assert "warning" not in done.stderr.lower(), done.stderr  # setuptools is satisfied with the layout
    (path,) = out.glob("navrl-*.whl")
    return path


def test_wheel_holds_every_module_config_and_layout(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = (
        {f"navrl/{f}" for f in _files(ROOT / "src" / "navrl", "*.py") if not f.startswith(("conf/", "assets/"))}
        | {f"navrl/conf/{f}" for f in _files(ROOT / "conf", "*.yaml")}
        | {f"navrl/assets/mazes/{f}" for f in _files(ROOT / "assets" / "mazes", "*.txt")}
    )
    assert len(expected) > 100
    assert expected - names == set()


def test_installed_wheel_composes_every_maze_and_agent_from_another_folder(wheel: Path, tmp_path: Path) -> None:
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target), str(wheel)],
                   check=True, capture_output=True)
    script = """
import sys, navrl
from navrl.envs.registry import MAZES, layout_path
from navrl.train import compose
assert navrl.__file__.startswith(sys.argv[1]), navrl.__file__
for maze in MAZES:
    assert layout_path(maze).is_file(), maze
mazes = [p.stem for p in __import__("pathlib").Path(sys.argv[1], "navrl", "conf", "maze").glob("*.yaml")]
agents = [p.stem for p in __import__("pathlib").Path(sys.argv[1], "navrl", "conf", "agent").glob("*.yaml")]
for maze in mazes:
    assert compose([f"maze={maze}"]).maze.name == maze
for agent in agents:
    assert compose([f"agent={agent}", "trainer=a3c"]).agent.name == agent
print(len(mazes), len(agents))
"""
    env = {**os.environ, "PYTHONPATH": str(target)}
    done = subprocess.run([sys.executable, "-c", script, str(target)], capture_output=True, text=True,
                          cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr
    mazes, agents = map(int, done.stdout.split())
    assert mazes == len(list((ROOT / "conf" / "maze").glob("*.yaml"))) and agents >= 12
