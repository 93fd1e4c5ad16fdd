"""Agent labels in reports: config names with the paper's ``*``, and the paper's spelling.

A run's agent is ``navrl.models.AGENTS`` name plus its options; reward clipping
(``reward_clip: true``, or a name ending in ``*``) makes it the paper's "*" agent,
reported apart from the unclipped one (``nav_a3c*`` vs ``nav_a3c``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

# The paper's names of the cores (Figure 2, Table 1).
_CORES = {"ff_a3c": "FF A3C", "lstm_a3c": "LSTM A3C", "nav_a3c": "Nav A3C"}


def agent_label(name: str, options: Mapping[str, Any] | None = None) -> str:
    """``name`` with one trailing ``*`` when the run clips rewards (by name or by ``reward_clip``)."""
    base = name.rstrip("*")
    clipped = name.endswith("*") or bool((options or {}).get("reward_clip", False))
    return base + ("*" if clipped else "")


def paper_name(label: str) -> str:
    """The paper's spelling of an agent label: ``nav_a3c_d1l*`` -> ``Nav A3C*+D1L``.

    Labels that are not ``<core>[_<heads>][*]`` of a known core come back unchanged.
    """
    star = "*" if label.endswith("*") else ""
    base = label.rstrip("*")
    for core, pretty in _CORES.items():
        if base == core:
            return pretty + star
        if base.startswith(core + "_"):
            return f"{pretty}{star}+{base[len(core) + 1:].upper()}"
    return label
