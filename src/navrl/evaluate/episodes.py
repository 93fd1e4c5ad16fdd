"""Test episodes: the agent (or a reference policy) run on fresh seeds, every step recorded.

:func:`record_episode` steps a maze env with a policy under ``torch.no_grad()`` and
returns an :class:`Episode`: per agent step the ground truth (position, heading,
square, position class, events, depth and loop-closure targets), the 60 Hz env
clock, and, for an agent, its value, policy, top-LSTM hidden and cell state (f_t
for FF A3C) and its auxiliary predictions. The metrics and figures of
``navrl.evaluate`` read nothing else.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.envs import EnvBase, TransformedEnv
from torchrl.envs.utils import step_mdp

from navrl import keys
from navrl.envs.maze_env import MazeEnv
from navrl.evaluate.config import PolicyMode
from navrl.models import Agent

ENV_HZ = 60  # the env clock (SPEC section 2)


@dataclasses.dataclass
class Episode:
    """One recorded episode, one entry per agent step ``t = 0 .. T-1``.

    Step ``t`` is observation ``t`` (the reset's at ``t = 0``), what the agent computed
    from it, the action it took, and the transition that followed: ``rewards[t]``,
    ``goal[t]`` and ``fruit[t]`` happened during that transition and ``env_clock[t]``
    is the env-step count at its end. ``respawned[t]`` marks observations that start
    a segment (``t = 0`` and the first observation after each goal). Agent fields
    are ``None`` for reference policies, auxiliary ones for agents without the head.
    """

    seed: int
    positions: np.ndarray  # (T, 2) world x, y in squares
    headings: np.ndarray  # (T,) radians
    cells: np.ndarray  # (T,) square index row * n_cols + col
    position_classes: np.ndarray  # (T,) index on the layout's position grid
    goal_cell: int  # square index of the episode's goal, -1 if none
    actions: np.ndarray  # (T,)
    rewards: np.ndarray  # (T,)
    goal: np.ndarray  # (T,) bool
    fruit: np.ndarray  # (T,) bool
    respawned: np.ndarray  # (T,) bool
    env_clock: np.ndarray  # (T,) int
    loop_closure: np.ndarray  # (T,) int, the target l_t of observation t
    depth: np.ndarray  # (T, rows, cols) float target in [0, 1]
    depth_class: np.ndarray  # (T, rows, cols) int target
    value: np.ndarray | None = None  # (T,) V(s_t)
    policy: np.ndarray | None = None  # (T, n_actions) pi(.|s_t)
    hidden: np.ndarray | None = None  # (T, H) h_t of the top LSTM, or f_t for FF A3C
    cell_state: np.ndarray | None = None  # (T, H) c_t of the top LSTM
    depth_pred: dict[str, np.ndarray] = dataclasses.field(default_factory=dict)  # head -> probs or values
    loop_prob: np.ndarray | None = None  # (T,) predicted P(l_t = 1)
    frames: np.ndarray | None = None  # (T, H, W, 3) uint8, when asked for
    fruit_states: list | None = None  # per step: [(x, y, kind, alive)], with the frames

    def __len__(self) -> int:
        return len(self.rewards)

    @property
    def score(self) -> float:
        return float(self.rewards.sum())

    @property
    def goal_steps(self) -> np.ndarray:
        """Indices ``t`` of the transitions that reached the goal."""
        return np.flatnonzero(self.goal)

    @property
    def goal_times_s(self) -> np.ndarray:
        """Seconds of env clock from the episode start to each goal reach."""
        return self.env_clock[self.goal] / ENV_HZ

    @property
    def segments(self) -> np.ndarray:
        """``(T,)`` segment index: 0 until the first respawn, then 1, 2, ..."""
        return np.cumsum(self.respawned) - 1


class AgentActor(TensorDictModuleBase):
    """The full agent network on one step, then an action: sampled from pi (the paper) or its argmax.

    Args:
        agent: a :class:`navrl.models.Agent`.
        mode: ``"sample"`` or ``"greedy"``.
        generator: the torch generator that samples actions (seeded per episode).
    """

    def __init__(self, agent: Agent, mode: PolicyMode = "sample", generator: torch.Generator | None = None) -> None:
        super().__init__()
        if mode not in ("sample", "greedy"):
            raise ValueError(f"policy mode must be 'sample' or 'greedy', got {mode!r}")
        self.agent = agent
        self.mode = mode
        self.generator = generator if generator is not None else torch.Generator()
        self.in_keys = list(agent.in_keys)
        self.out_keys = [*agent.out_keys, keys.ACTION]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        self.agent(tensordict)
        logits = tensordict.get(keys.LOGITS)
        if self.mode == "greedy":
            action = logits.argmax(-1)
        else:
            action = torch.multinomial(logits.softmax(-1), 1, generator=self.generator).squeeze(-1)
        tensordict.set(keys.ACTION, action)
        return tensordict


class UniformRandomPolicy(TensorDictModuleBase):
    """The uniform-random reference: every action equally likely at every step."""

    def __init__(self, n_actions: int, generator: torch.Generator | None = None) -> None:
        super().__init__()
        self.n_actions = n_actions
        self.generator = generator if generator is not None else torch.Generator()
        self.in_keys = []
        self.out_keys = [keys.ACTION]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        tensordict.set(keys.ACTION, torch.randint(self.n_actions, (), generator=self.generator))
        return tensordict


def episode_seeds(seed: int, n: int) -> list[int]:
    """Env seeds of ``n`` test episodes: derived from ``seed``, apart from the training seeds.

    Training envs use ``seed * 1_000_003 + ...`` (``navrl.train.run.env_seed``), small
    numbers; test seeds come from a ``SeedSequence`` tagged for evaluation, 32-bit.
    """
    states = np.random.SeedSequence([seed, 0x6E61_7672]).spawn(n)
    return [int(s.generate_state(1)[0]) for s in states]


def base_env(env: EnvBase) -> MazeEnv:
    """The ``MazeEnv`` under any transforms."""
    return env.base_env if isinstance(env, TransformedEnv) else env


def record_episode(env: EnvBase, policy: TensorDictModuleBase, *, seed: int, frames: bool = False,
                   max_steps: int | None = None) -> Episode:
    """Run one episode of ``policy`` on ``env`` from a reset seeded ``seed``.

    Args:
        env: a ``MazeEnv``, wrapped in the agent's transform when ``policy`` is an agent.
        policy: writes ``action`` (an :class:`AgentActor`, a reference policy, the
            scripted controller); any agent outputs it writes are recorded.
        seed: env seed of the episode (spawns, headings, goal draws).
        frames: also keep the first-person frames and fruit states (for a video).
        max_steps: stop after this many agent steps even if not truncated.
    """
    maze = base_env(env)
    env.set_seed(seed)
    td = env.reset()
    steps: list[TensorDictBase] = []
    clock: list[int] = []
    fruit_states: list = []
    with torch.no_grad():
        while max_steps is None or len(steps) < max_steps:
            if frames:
                fruit_states.append(maze.fruit_state())
            td = env.step(policy(td))
            clock.append(maze.env_steps)
            # Pixels are the bulk of a step; keep them only for a video.
            steps.append(td if frames else td.exclude(keys.PIXELS, ("next", keys.PIXELS)))
            if bool(td.get(("next", keys.DONE))):
                break
            # keep_other=False: the agent's outputs are written afresh at every step.
            td = step_mdp(td, keep_other=False)
    data = torch.stack(steps)
    return _to_episode(data, np.asarray(clock), seed, fruit_states if frames else None)


def _numpy(data: TensorDictBase, key) -> np.ndarray | None:
    value = data.get(key, None)
    return None if value is None else value.detach().cpu().numpy()


def _to_episode(data: TensorDictBase, clock: np.ndarray, seed: int, fruit_states: list | None) -> Episode:
    nxt = data.get("next")
    hidden = _numpy(data, keys.HIDDEN)
    if hidden is None:
        hidden = _numpy(data, keys.FEATURES)  # FF A3C: the paper decodes f_t
    cell = None
    for key in (keys.RECURRENT_STATE_C2, keys.RECURRENT_STATE_C):  # the top LSTM's c_t
        if ("next", key) in data.keys(include_nested=True):
            cell = _numpy(nxt, key).reshape(len(data), -1)
            break
    logits = data.get(keys.LOGITS, None)
    value = _numpy(data, keys.STATE_VALUE)
    depth_pred = {}
    for name, key in (("depth_d1", keys.PRED_DEPTH_D1), ("depth_d2", keys.PRED_DEPTH_D2)):
        pred = data.get(key, None)
        if pred is not None:
            # Classification heads give (..., K) logits: keep probabilities; [MSE] heads values.
            depth_pred[name] = (pred.softmax(-1) if pred.dim() == 4 else pred).numpy()
    loop = data.get(keys.PRED_LOOP_CLOSURE, None)
    return Episode(
        seed=seed,
        positions=_numpy(data, keys.POSITION),
        headings=_numpy(data, keys.HEADING).reshape(-1),
        cells=_numpy(data, keys.CELL),
        position_classes=_numpy(data, keys.POSITION_CLASS),
        goal_cell=int(data.get(keys.GOAL_CELL)[0]),
        actions=_numpy(data, keys.ACTION),
        rewards=_numpy(nxt, keys.REWARD).reshape(-1),
        goal=_numpy(nxt, keys.GOAL_REACHED).reshape(-1),
        fruit=_numpy(nxt, keys.FRUIT_EATEN).reshape(-1),
        respawned=_numpy(data, keys.RESPAWNED).reshape(-1),
        env_clock=clock,
        loop_closure=_numpy(data, keys.LOOP_CLOSURE).reshape(-1),
        depth=_numpy(data, keys.DEPTH),
        depth_class=_numpy(data, keys.DEPTH_CLASS),
        value=None if value is None else value.reshape(-1),
        policy=None if logits is None else logits.softmax(-1).numpy(),
        hidden=hidden,
        cell_state=cell,
        depth_pred=depth_pred,
        loop_prob=None if loop is None else loop.softmax(-1)[..., 1].numpy(),
        frames=_numpy(data, keys.PIXELS),
        fruit_states=fruit_states,
    )
