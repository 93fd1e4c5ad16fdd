"""Signals and worker processes: what a long job needs when a cluster stops it.

The trainer's process catches SIGTERM (what Slurm sends before it kills a job)
and SIGINT (Ctrl-C) with :class:`GracefulStop`: the signal only raises a flag,
the trainer finishes the update in progress, writes a checkpoint and raises
:class:`TrainingInterrupted`, which exits with status 128 + the signal number
without a traceback. A second SIGINT interrupts at once.

Worker processes (collector workers and A3C workers) call
:func:`prepare_worker_process` first: they ignore SIGINT, so Ctrl-C in a
terminal (sent to the whole process group) reaches them only through the
trainer's orderly shutdown, and on Linux they are killed when the trainer dies
(``PR_SET_PDEATHSIG``), so a ``kill -9`` of the trainer leaves no orphan
rendering on its own. SIGTERM keeps its default in workers (TorchRL terminates
its workers with it).
"""

from __future__ import annotations

import ctypes
import logging
import signal
import sys
from pathlib import Path
from types import FrameType
from typing import Any

logger = logging.getLogger(__name__)

_PR_SET_PDEATHSIG = 1


class TrainingInterrupted(SystemExit):
    """Training stopped by a signal after writing a checkpoint; exits with status 128 + the signal number.

    A ``SystemExit``: a command-line run ends with that status and no traceback;
    code calling :func:`navrl.train.train` can catch it by this name.

    Attributes:
        signal: the signal's number.
        agent_steps: the agent steps the checkpoint holds.
        checkpoint: its path.
    """

    def __init__(self, signum: int, agent_steps: int, checkpoint: Path) -> None:
        super().__init__(128 + signum)
        self.signal, self.agent_steps, self.checkpoint = signum, agent_steps, checkpoint

    def __str__(self) -> str:
        return (f"training stopped by {signal.Signals(self.signal).name} at {self.agent_steps} agent steps; "
                f"checkpoint {self.checkpoint}; run the same command again to resume")


class WorkerFailure(RuntimeError):
    """Worker processes kept dying (``max_worker_restarts`` used up); the run stopped with a checkpoint."""


class GracefulStop:
    """Context manager that turns SIGTERM and SIGINT into a flag (:attr:`signum`) while it is active.

    It also ignores SIGXFSZ, so that a file-size limit fails a checkpoint write
    with an error (the previous checkpoint kept) rather than killing the trainer.
    Installs handlers only in the main thread (Python allows no other); elsewhere
    it is inert. The previous handlers come back on exit.
    """

    SIGNALS = (signal.SIGTERM, signal.SIGINT)

    def __init__(self) -> None:
        self.signum: int | None = None
        self._previous: dict[int, Any] = {}

    @property
    def requested(self) -> bool:
        return self.signum is not None

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.signum == signal.SIGINT and signum == signal.SIGINT:
            raise KeyboardInterrupt  # a second Ctrl-C: stop now
        self.signum = signum
        logger.warning("%s received: stopping after this update and writing a checkpoint",
                       signal.Signals(signum).name)

    def __enter__(self) -> GracefulStop:
        import threading

        if threading.current_thread() is threading.main_thread():
            for s in self.SIGNALS:
                self._previous[s] = signal.signal(s, self._handle)
            if hasattr(signal, "SIGXFSZ"):  # a file-size limit (ulimit -f) then fails a write with EFBIG
                self._previous[signal.SIGXFSZ] = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        return self

    def __exit__(self, *exc: Any) -> None:
        for s, handler in self._previous.items():
            signal.signal(s, handler)
        self._previous.clear()


def prepare_worker_process(*, ignore_sigterm: bool = False) -> None:
    """In a worker process: ignore SIGINT (and SIGTERM if asked) and die with the parent (Linux).

    A no-op in the main process. A3C workers ignore SIGTERM too: their trainer
    stops them through an event after its checkpoint, so a SIGTERM sent to the
    whole job (Slurm's) does not kill them halfway through an update.
    """
    import multiprocessing

    if multiprocessing.parent_process() is None:
        return  # an env factory called in the trainer itself keeps the trainer's handlers
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if ignore_sigterm:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError) as err:  # no prctl: orphans are then possible after a kill -9
            logger.debug("PR_SET_PDEATHSIG unavailable: %s", err)
