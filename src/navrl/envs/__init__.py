"""Maze worlds: layouts, MJCF, and the TorchRL environment."""

from navrl.envs.actions import ACTION_NAMES, NUM_ACTIONS
from navrl.envs.layout import Layout, LayoutError, load_layout, parse_layout
from navrl.envs.make import make_env
from navrl.envs.maze_env import MazeConfig, MazeEnv
from navrl.envs.registry import MAZES, maze_names

__all__ = ["ACTION_NAMES", "NUM_ACTIONS", "Layout", "LayoutError", "MAZES", "MazeConfig", "MazeEnv",
           "load_layout", "make_env", "maze_names", "parse_layout"]
