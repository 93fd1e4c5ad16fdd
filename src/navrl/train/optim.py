"""A3C's shared RMSProp and the linear learning-rate annealing (paper, appendix B).

Mnih et al. (2016, section 4 and supplementary section 8) share the RMSProp
statistics across the asynchronous workers and use neither momentum nor
centring ("Shared RMSProp"); the paper follows them ("the same RMSProp
algorithm without momentum or centering of the variance"). Per parameter,

    g     <- alpha * g + (1 - alpha) * grad^2
    theta <- theta - lr * grad / sqrt(g + eps)

with alpha = 0.99 and eps = 0.1, the epsilon inside the square root as in the
A3C paper's update (``torch.optim.RMSprop`` adds it outside). The statistics live
in shared memory, so every worker process updates the same ``g``. The learning
rate is annealed linearly to zero over the budget, as in A3C.
"""

from __future__ import annotations

from collections.abc import Iterable

import torch
from torch.optim import Optimizer


class SharedRMSprop(Optimizer):
    """RMSProp without momentum or centring, statistics in shared memory (A3C's "Shared RMSProp").

    Args:
        params: the shared model's parameters (``model.share_memory()`` first for Hogwild).
        lr: learning rate (swept in [1e-4, 5e-4] in the paper).
        alpha: decay of the squared-gradient average (0.99).
        eps: added to the average inside the square root (0.1).
    """

    def __init__(self, params: Iterable[torch.nn.Parameter], lr: float = 2e-4, alpha: float = 0.99,
                 eps: float = 0.1) -> None:
        if lr < 0 or not 0 <= alpha < 1 or eps <= 0:
            raise ValueError(f"need lr >= 0, 0 <= alpha < 1 and eps > 0; got {lr}, {alpha}, {eps}")
        super().__init__(params, {"lr": lr, "alpha": alpha, "eps": eps, "initial_lr": lr})
        # Created eagerly so they can be moved to shared memory before workers start.
        for group in self.param_groups:
            for p in group["params"]:
                state = self.state[p]
                state["step"] = torch.zeros(())
                state["square_avg"] = torch.zeros_like(p, memory_format=torch.preserve_format)

    def share_memory(self) -> SharedRMSprop:
        """Moves the statistics to shared memory (call in the parent, before starting workers)."""
        for state in self.state.values():
            for value in state.values():
                value.share_memory_()
        return self

    @torch.no_grad()
    def step(self, closure=None):  # noqa: ANN001, ANN201 (torch's signature)
        loss = None
        if closure is not None:
            with torch.enable_grad():
                loss = closure()
        for group in self.param_groups:
            lr, alpha, eps = group["lr"], group["alpha"], group["eps"]
            for p in group["params"]:
                if p.grad is None:
                    continue
                state = self.state[p]
                state["step"].add_(1)
                square_avg = state["square_avg"]
                square_avg.mul_(alpha).addcmul_(p.grad, p.grad, value=1 - alpha)
                p.addcdiv_(p.grad, square_avg.add(eps).sqrt_(), value=-lr)
        return loss


def annealed_lr(initial_lr: float, agent_steps: int, total_steps: int) -> float:
    """``initial_lr`` decayed linearly to zero at ``total_steps`` agent steps (A3C's schedule)."""
    if total_steps <= 0:
        return initial_lr
    return initial_lr * max(0.0, 1.0 - agent_steps / total_steps)


class SplitOptimizer:
    """Two optimisers over the same parameters: one for the RL loss, one for the auxiliary losses.

    Each keeps its own statistics (``trainer.aux_update=separate``), so an auxiliary
    gradient much larger than the RL one does not shrink the RL step, as it does when
    one Adam normalises their sum. Checkpoints hold both states.
    """

    def __init__(self, rl: Optimizer, aux: Optimizer) -> None:
        self.rl, self.aux = rl, aux

    @property
    def param_groups(self) -> list[dict]:
        return [*self.rl.param_groups, *self.aux.param_groups]

    def zero_grad(self, set_to_none: bool = True) -> None:
        self.rl.zero_grad(set_to_none=set_to_none)
        self.aux.zero_grad(set_to_none=set_to_none)

    def state_dict(self) -> dict:
        return {"rl": self.rl.state_dict(), "aux": self.aux.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        if set(state) != {"rl", "aux"}:
            raise ValueError("not the state of a split (RL and auxiliary) optimiser")
        self.rl.load_state_dict(state["rl"])
        self.aux.load_state_dict(state["aux"])


def set_lr(optimizer: Optimizer | SplitOptimizer, lr: float) -> None:
    """Sets every parameter group's learning rate."""
    for group in optimizer.param_groups:
        group["lr"] = lr
