"""The ``navrl-play`` loop: a pygame window on a maze env, a person's keys as the agent's actions.

The view is the agent's own 84 x 84 frame scaled up (nearest neighbour, ``scale``
times), so a person sees exactly the pixels the agent sees; rendering at a higher
resolution would give the person more than the agent gets. Beside it, a small map
with the agent's position (``M`` switches it; the paper's humans saw none, so a
reference should be played without it: ``--no-map``), and a line with the score,
the time left and the goals so far.

One agent step per frame while a movement key is held, at the agent's rate (60 Hz
clock, action repeat 4: 15 steps per second); with no movement key held the game
waits, the episode clock stopped, so every step is one of the agent's 8 actions and
the recording replays through the env exactly. ``P`` pauses, ``Escape`` ends the
episode early (recorded, not complete), closing the window ends the session
(the episode being played is kept as not complete). The session file is
rewritten after every episode (:mod:`navrl.play.record`).
"""

from __future__ import annotations

import datetime
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import torch
from tensordict import TensorDict

from navrl import keys
from navrl.play.controls import action_for, controls
from navrl.play.record import HumanEpisode, write_session
from navrl.view.maps import char_px, map_pixel, map_raster

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
import pygame  # noqa: E402

AGENT_STEPS_PER_S = 15
HUD_PX = 28


def default_path(maze: str) -> Path:
    """``runs/human/<maze>/<time>.json``."""
    stamp = datetime.datetime.now().strftime("%Y-%m-%d_%H-%M-%S")
    return Path("runs") / "human" / maze / f"{stamp}.json"


class PlayGame:
    """A session of ``episodes`` episodes on ``maze``; :meth:`run` plays them and returns the records.

    Args:
        maze: a registered maze name or a layout path.
        seed: episode ``k`` starts from env seed ``seed + k``.
        episodes: how many to play.
        out: the session file (default :func:`default_path`).
        show_map: start with the map shown.
        scale: window pixels per agent pixel.
        realtime: hold the agent's 15 steps per second (tests turn it off).
        events: where events come from (``pygame.event.get``; tests inject their own).
        env_options: ``make_env`` options (the image size stays the agent's by default).
    """

    def __init__(self, maze: str, *, seed: int = 0, episodes: int = 1, out: str | Path | None = None,
                 show_map: bool = True, scale: int = 6, realtime: bool = True,
                 events: Callable[[], Iterable[Any]] | None = None, env_options: dict[str, Any] | None = None):
        import navrl

        if episodes < 1:
            raise ValueError(f"episodes must be at least 1, got {episodes}")
        if scale < 1:
            raise ValueError(f"scale must be at least 1, got {scale}")
        self.maze, self.seed, self.episodes, self.scale = maze, seed, episodes, scale
        self.env_options = dict(env_options or {})
        self.env = navrl.make_env(maze, seed=seed, **self.env_options)
        self.out = Path(out) if out is not None else default_path(self.env.layout.name)
        self.show_map, self.realtime = show_map, realtime
        self._events = events or pygame.event.get
        self._held: set[str] = set()
        self.records: list[HumanEpisode] = []

    # ------------------------------------------------------------ window
    def _open(self) -> None:
        pygame.display.init()
        pygame.font.init()
        cfg = self.env.config
        self._view = (cfg.width * self.scale, cfg.height * self.scale)
        layout = self.env.layout
        self._map_px = max(2, int((self._view[1] // 2) // layout.extent[1]))  # pixels per cell
        raster = map_raster(layout, self._map_px)
        self._map = pygame.surfarray.make_surface(raster.transpose(1, 0, 2))
        width = self._view[0] + raster.shape[1] + 12
        self._screen = pygame.display.set_mode((width, self._view[1] + HUD_PX))
        pygame.display.set_caption(f"navrl-play {self.maze}")
        self._font = pygame.font.Font(None, 24)
        self._clock = pygame.time.Clock()

    def _draw(self, pixels: torch.Tensor, score: float, goals: int, paused: bool) -> None:
        screen = self._screen
        screen.fill((20, 20, 24))
        frame = pygame.surfarray.make_surface(pixels.numpy().transpose(1, 0, 2))
        screen.blit(pygame.transform.scale(frame, self._view), (0, HUD_PX))
        if self.show_map:
            x0 = self._view[0] + 6
            screen.blit(self._map, (x0, HUD_PX))
            x, y, _ = self.env.pose
            u, v = map_pixel(self.env.layout, self._map_px, x, y)
            pygame.draw.circle(screen, (230, 40, 40), (x0 + int(u), HUD_PX + int(v)),
                               max(2, int(char_px(self.env.layout, self._map_px) // 3)))
        left = max(0, self.env.episode_steps - self.env.env_steps) / 60
        text = f"score {score:g}   time left {left:5.1f} s   goals {goals}" + ("   PAUSED (P)" if paused else "")
        screen.blit(self._font.render(text, True, (235, 235, 235)), (8, 6))
        pygame.display.flip()

    # ------------------------------------------------------------ loop
    def _handle(self, state: dict[str, bool]) -> None:
        for event in self._events():
            if event.type == pygame.QUIT:
                state["quit"] = True
            elif event.type == pygame.KEYDOWN:
                name = pygame.key.name(event.key)
                if name == "escape":
                    state["end"] = True
                elif name == "p":
                    state["paused"] = not state["paused"]
                elif name == "m":
                    self.show_map = not self.show_map
                else:
                    self._held.add(name)
            elif event.type == pygame.KEYUP:
                self._held.discard(pygame.key.name(event.key))

    def _episode(self, k: int) -> tuple[HumanEpisode, bool]:
        """Plays episode ``k``; returns it and whether the session should stop."""
        env = self.env
        env.set_seed(self.seed + k)
        td = env.reset()
        started = datetime.datetime.now().isoformat(timespec="seconds")
        actions: list[int] = []
        rewards: list[float] = []
        trajectory = [list(map(float, env.pose))]
        goal_times: list[float] = []
        map_steps = 0
        state = {"quit": False, "end": False, "paused": False}
        done = False
        self._held.clear()
        while not done:
            self._handle(state)
            if state["quit"] or state["end"]:
                break
            action = None if state["paused"] else action_for(controls(self._held))
            if action is not None:
                td.set(keys.ACTION, torch.tensor(action))
                out = env.step(td)["next"]
                actions.append(action)
                rewards.append(float(out[keys.REWARD]))
                trajectory.append(list(map(float, env.pose)))
                map_steps += self.show_map
                if bool(out[keys.GOAL_REACHED]):
                    goal_times.append(env.env_steps / 60)
                done = bool(out[keys.DONE])
                td = TensorDict(out.exclude(keys.REWARD, keys.DONE, keys.TERMINATED, keys.TRUNCATED), batch_size=[])
            self._draw(td[keys.PIXELS], sum(rewards), len(goal_times), state["paused"])
            if self.realtime:
                self._clock.tick(AGENT_STEPS_PER_S)
        episode = HumanEpisode(seed=self.seed + k, complete=done, actions=actions, rewards=rewards,
                               trajectory=trajectory, goal_times_s=goal_times, env_steps=env.env_steps,
                               map_shown=map_steps > 0, started=started)
        return episode, state["quit"]

    def run(self) -> list[HumanEpisode]:
        """Plays the session; the file holds every finished episode after each one."""
        self._open()
        try:
            for k in range(self.episodes):
                episode, stop = self._episode(k)
                if episode.actions:  # an episode quit before its first step is not one
                    self.records.append(episode)
                    write_session(self.out, self.maze, self.env_options, self.records)
                if stop:
                    break
        finally:
            pygame.display.quit()
            self.env.close()
        return self.records


def scripted_events(script: Iterable[tuple[str, str]]) -> Callable[[], list[Any]]:
    """An event source for tests and demos: each call returns the next frame's events.

    ``script`` yields ``(kind, key)`` per frame: ``("down", "w")``, ``("up", "w")``,
    ``("none", "")`` for a frame without events, ``("quit", "")``. After the script,
    every call returns a quit event.
    """
    frames = iter(script)

    def events() -> list[Any]:
        kind, key = next(frames, ("quit", ""))
        if kind == "none":
            return []
        if kind == "quit":
            return [pygame.event.Event(pygame.QUIT)]
        etype = pygame.KEYDOWN if kind == "down" else pygame.KEYUP
        return [pygame.event.Event(etype, key=pygame.key.key_code(key))]

    return events
