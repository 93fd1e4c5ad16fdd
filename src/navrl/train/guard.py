"""Skipping updates with a NaN or inf loss term or gradient, and stopping when they persist.

A non-finite loss or gradient norm would poison every parameter in one
optimiser step. :class:`NonFiniteGuard` inspects each update before the step:
a non-finite one is skipped (and counted); ``limit`` of them in a row raise
:class:`NonFiniteLossError`, which names the first offending term, after the
trainer has saved the last finite parameters.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from typing import Any

logger = logging.getLogger(__name__)


class NonFiniteLossError(RuntimeError):
    """``limit`` updates in a row had a NaN or inf loss term or gradient."""

    def __init__(self, term: str, in_a_row: int, agent_steps: int) -> None:
        super().__init__(
            f"{in_a_row} updates in a row had a non-finite {term} (last at {agent_steps} agent steps); they were "
            f"skipped and the checkpoint holds the last finite parameters. Lower trainer.lr, check the "
            f"inputs of {term}, or raise trainer.max_nonfinite_updates"
        )
        self.term, self.in_a_row, self.agent_steps = term, in_a_row, agent_steps


def _as_float(value: Any) -> float:
    return float(value.detach()) if hasattr(value, "detach") else float(value)


def first_nonfinite(losses: Mapping[str, Any], grad_norm: float) -> str | None:
    """The name of the first ``loss_*`` term that is NaN/inf, ``"grad_norm"`` if only the gradient is, else ``None``."""
    for name, value in losses.items():
        if name.startswith("loss_") and not math.isfinite(_as_float(value)):
            return name
    return None if math.isfinite(_as_float(grad_norm)) else "grad_norm"


class NonFiniteGuard:
    """Counts non-finite updates: in total and in a row.

    Args:
        limit: updates in a row before :meth:`check` raises.
    """

    def __init__(self, limit: int) -> None:
        self.limit = int(limit)
        self.skipped = 0
        self.in_a_row = 0

    def check(self, losses: Mapping[str, Any], grad_norm: float, agent_steps: int) -> bool:
        """``True`` if the update may be applied; ``False`` to skip it.

        Raises:
            NonFiniteLossError: the ``limit``-th non-finite update in a row.
        """
        term = first_nonfinite(losses, grad_norm)
        if term is None:
            self.in_a_row = 0
            return True
        self.skipped += 1
        self.in_a_row += 1
        logger.warning("skipped an update with a non-finite %s at %d agent steps (%d in a row)",
                       term, agent_steps, self.in_a_row)
        if self.in_a_row >= self.limit:
            raise NonFiniteLossError(term, self.in_a_row, agent_steps)
        return False
