"""Training checkpoints: written atomically, loaded with ``weights_only=True`` (SPEC section 8).

A checkpoint holds the agent's parameters, the optimiser's statistics, the step
counters, the RNG states and the learning curve so far; ``navrl-train`` resumes
from a run directory's ``checkpoints/last.pt``. Every entry is a tensor, a
number, a string or a list/dict of those, so ``torch.load(weights_only=True)``
reads it without unpickling arbitrary objects.
"""

from __future__ import annotations

import dataclasses
import logging
import pickle
import random
from pathlib import Path
from typing import Any

import numpy as np
import torch

from navrl.models.agents import same_agent_fields
from navrl.train.atomic import atomic_write

logger = logging.getLogger(__name__)

FORMAT = "navrl-checkpoint-1"
LAST = "last.pt"


class CheckpointError(RuntimeError):
    """A checkpoint that cannot be read, or that belongs to another agent."""


def checkpoint_path(run_dir: str | Path) -> Path:
    """``<run_dir>/checkpoints/last.pt``."""
    return Path(run_dir) / "checkpoints" / LAST


def rng_state() -> dict[str, Any]:
    """Torch, NumPy and Python global RNG states, as tensors and plain values."""
    kind, keys_, pos, has_gauss, cached = np.random.get_state()
    return {
        "torch": torch.get_rng_state(),
        "numpy": {"kind": kind, "keys": torch.from_numpy(keys_.astype(np.int64)), "pos": int(pos),
                  "has_gauss": int(has_gauss), "cached": float(cached)},
        "python": list(_tuples_to_lists(random.getstate())),
    }


def set_rng_state(state: dict[str, Any]) -> None:
    """Restores what :func:`rng_state` saved."""
    torch.set_rng_state(state["torch"])
    n = state["numpy"]
    np.random.set_state((n["kind"], n["keys"].numpy().astype(np.uint32), n["pos"], n["has_gauss"], n["cached"]))
    version, internal, gauss = state["python"]
    random.setstate((version, tuple(internal), gauss))


def _tuples_to_lists(x: Any) -> Any:
    return [_tuples_to_lists(v) for v in x] if isinstance(x, tuple) else x


def save_checkpoint(path: str | Path, *, agent: torch.nn.Module, optimizer: torch.optim.Optimizer,
                    counters: dict[str, int], curve: dict[str, Any], extra: dict[str, Any] | None = None) -> Path:
    """Writes a checkpoint atomically (temp file in the same folder, then ``os.replace``).

    Args:
        path: the file to write (parents are created).
        agent: an :class:`navrl.models.Agent` (its name and config are stored to check on load).
        optimizer: its ``state_dict()`` is stored (RMSProp statistics, step counts).
        counters: step counters (``agent_steps``, ``updates``, ...).
        curve: :meth:`LearningCurve.state_dict`.
        extra: more plain entries (e.g. the trainer's name).

    Raises:
        RunDirError: the file could not be written (disk full, no permission); the
            previous checkpoint at ``path`` is unchanged.
    """
    path = Path(path)
    config = getattr(agent, "config", None)
    payload = {
        "format": FORMAT,
        "agent": getattr(agent, "name", type(agent).__name__),
        "agent_config": dataclasses.asdict(config) if dataclasses.is_dataclass(config) else {},
        "model": agent.state_dict(),
        "optimizer": optimizer.state_dict(),
        "counters": {k: int(v) for k, v in counters.items()},
        "rng": rng_state(),
        "curve": curve,
        "extra": dict(extra or {}),
    }
    atomic_write(path, lambda f: torch.save(payload, f))
    logger.info("checkpoint: %s at %s agent steps", path, counters.get("agent_steps"))
    return path


def with_defaults(values: dict[str, Any], cls: type) -> dict[str, Any]:
    """``values`` with every field of dataclass ``cls`` it lacks at its default (a setting added since it was saved)."""
    missing = {f.name: f.default for f in dataclasses.fields(cls)
               if f.name not in values and f.default is not dataclasses.MISSING}
    return {**missing, **values}


def load_checkpoint(path: str | Path, *, agent: torch.nn.Module | None = None) -> dict[str, Any]:
    """Reads a checkpoint with ``torch.load(weights_only=True)`` and checks it belongs to ``agent``.

    Raises:
        FileNotFoundError: no file at ``path``.
        CheckpointError: the file is not a readable navrl checkpoint (truncated,
            corrupt, another format), or it was written for another agent
            (name or config differ).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no checkpoint at {path}")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except (RuntimeError, EOFError, OSError, ValueError, pickle.UnpicklingError) as err:
        raise CheckpointError(f"{path} is not a readable navrl checkpoint (corrupt or truncated?): {err}") from err
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise CheckpointError(f"{path} is not a navrl checkpoint (expected format {FORMAT!r})")
    if agent is not None:
        name = getattr(agent, "name", type(agent).__name__)
        config_obj = getattr(agent, "config", None)
        config = dataclasses.asdict(config_obj) if dataclasses.is_dataclass(config_obj) else {}
        saved = with_defaults(payload["agent_config"], type(config_obj)) if config else payload["agent_config"]
        if payload["agent"] != name or _normalise(same_agent_fields(saved)) != _normalise(same_agent_fields(config)):
            raise CheckpointError(
                f"{path} was written for agent {payload['agent']!r} ({payload['agent_config']}), "
                f"not {name!r} ({config}); use another run directory or the same agent"
            )
        _check_shapes(path, payload["model"], agent.state_dict())
    return payload


def _check_shapes(path: Path, saved: dict[str, torch.Tensor], expected: dict[str, torch.Tensor]) -> None:
    """Same parameter names and shapes, or an error that says which and why."""
    missing, extra = sorted(set(expected) - set(saved)), sorted(set(saved) - set(expected))
    if missing or extra:
        raise CheckpointError(f"{path} does not fit this agent: missing {missing[:5]}, unexpected {extra[:5]}")
    for name, value in expected.items():
        if tuple(saved[name].shape) != tuple(value.shape):
            raise CheckpointError(
                f"{path}: parameter {name} has shape {tuple(saved[name].shape)} in the checkpoint but "
                f"{tuple(value.shape)} here: the env differs from the one the run trained with (image size, "
                f"depth-target shape or action count); use the maze options in the run's train_config.json"
            )


def _normalise(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _normalise(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_normalise(v) for v in x]
    return x
