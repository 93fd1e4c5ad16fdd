"""Faults a long run meets, for real: NaN losses, dead workers, kill -9, SIGTERM, a full or unwritable disk."""

from __future__ import annotations

import csv
import math
import multiprocessing
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest
import torch

import navrl.cli.train
import navrl.train.a3c as a3c
import navrl.train.batched as batched
from navrl.train import CheckpointError, TrainConfig, load_checkpoint, save_checkpoint, train
from navrl.train.atomic import RunDirError
from navrl.train.checkpoint import checkpoint_path
from navrl.train.guard import NonFiniteGuard, NonFiniteLossError, first_nonfinite
from navrl.train.signals import TrainingInterrupted, WorkerFailure

MAZE = {"name": "tiny", "options": {"width": 32, "height": 32, "episode_steps": 120}}
CLI = ["maze=tiny", "maze.options.width=32", "maze.options.height=32", "maze.options.episode_steps=120",
       "agent=nav_a3c_d2", "trainer.chunk_len=20", "trainer.num_workers=1", "trainer.envs_per_worker=2",
       "trainer.checkpoint_every=100", "curve_window=100", "progress=false", "logger=none"]


def _config(trainer: str, total_steps: int, **kw) -> TrainConfig:
    kw = {"num_workers": 1, "envs_per_worker": 2, "checkpoint_every": 10_000, **kw}
    return TrainConfig(trainer=trainer, maze=MAZE, agent={"name": "nav_a3c_d2"}, total_steps=total_steps,
                       chunk_len=20, lr=1e-3, rmsprop_eps=1e-5, curve_window=100, log_every=1,
                       progress=False, logger="", **kw)


def _curve_ends(run_dir: Path) -> list[int]:
    path = run_dir / "curve.csv"
    return [int(r["agent_steps"]) for r in csv.DictReader(path.open())] if path.exists() else []


# ---------------------------------------------------------------- NaN and inf
def test_guard_skips_counts_and_stops_after_the_limit() -> None:
    guard = NonFiniteGuard(limit=3)
    finite = {"loss_objective": torch.tensor(1.0), "loss_depth_d2": torch.tensor(2.0)}
    bad = {"loss_objective": torch.tensor(1.0), "loss_depth_d2": torch.tensor(math.nan)}
    assert first_nonfinite(finite, 1.0) is None
    assert first_nonfinite(bad, 1.0) == "loss_depth_d2"
    assert first_nonfinite(finite, math.inf) == "grad_norm"
    assert guard.check(finite, 1.0, 10) and not guard.check(bad, 1.0, 20) and not guard.check(bad, 1.0, 30)
    assert guard.check(finite, 1.0, 40)  # a finite update resets the streak
    assert (guard.skipped, guard.in_a_row) == (2, 0)
    assert not guard.check(bad, 1.0, 50) and not guard.check(bad, 1.0, 60)
    with pytest.raises(NonFiniteLossError, match=r"3 updates in a row had a non-finite loss_depth_d2 \(last at 70"):
        guard.check(bad, 1.0, 70)
    assert guard.skipped == 5


def _poison_depth_loss(monkeypatch: pytest.MonkeyPatch, bad_updates: set[int]) -> list[int]:
    """Makes the ``loss_depth_d2`` of the learner's n-th loss call (0-based, in ``bad_updates``) NaN."""
    calls: list[int] = []
    make_loss = batched.make_loss

    def poisoned(*args, **kwargs):
        loss = make_loss(*args, **kwargs)

        def forward(data):
            out = loss(data)
            if len(calls) in bad_updates:
                out["loss_depth_d2"] = out["loss_depth_d2"] * math.nan  # NaN gradients too
            calls.append(len(calls))
            return out

        return forward

    monkeypatch.setattr(batched, "make_loss", poisoned)
    return calls


def test_batched_skips_nan_updates_and_goes_on(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    _poison_depth_loss(monkeypatch, {1, 2})
    summary = train(_config("batched", 200, max_nonfinite_updates=3), tmp_path)
    assert summary["skipped_updates"] == 2 and summary["updates"] == 5 - 2
    model = load_checkpoint(checkpoint_path(tmp_path))["model"]
    assert all(torch.isfinite(v).all() for v in model.values())


def test_batched_stops_after_nan_in_a_row_with_the_last_finite_parameters(tmp_path, monkeypatch) -> None:
    _poison_depth_loss(monkeypatch, set(range(2, 100)))
    with pytest.raises(NonFiniteLossError, match="3 updates in a row had a non-finite loss_depth_d2"):
        train(_config("batched", 400, max_nonfinite_updates=3), tmp_path)
    saved = load_checkpoint(checkpoint_path(tmp_path))
    assert saved["counters"]["updates"] == 2 and saved["counters"]["skipped_updates"] == 3
    assert saved["counters"]["agent_steps"] == 5 * 40
    assert all(torch.isfinite(v).all() for v in saved["model"].values())


def test_a3c_worker_reports_nan_in_a_row_and_the_run_stops(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    # The workers act and learn on the parent's shared parameters: NaN weights of the D2 depth
    # head there (acting stays finite) make every worker's depth loss NaN.
    build_agent = a3c.build_agent

    def poisoned(cfg):
        agent, action_repeat = build_agent(cfg)
        names = [n for n, _ in agent.named_parameters() if n.startswith("heads.depth_d2") and n.endswith("weight")]
        assert names, [n for n, _ in agent.named_parameters()]
        with torch.no_grad():
            for n, p in agent.named_parameters():
                if n in names:
                    p.fill_(math.nan)
        return agent, action_repeat

    monkeypatch.setattr(a3c, "build_agent", poisoned)
    with pytest.raises(NonFiniteLossError, match="2 updates in a row had a non-finite loss_depth_d2"):
        train(_config("a3c", 400, max_nonfinite_updates=2), tmp_path)
    counters = load_checkpoint(checkpoint_path(tmp_path))["counters"]
    assert counters["skipped_updates"] == 2 and counters["updates"] == 0 and counters["agent_steps"] == 40


# ---------------------------------------------------------------- dead workers
def _kill_a_worker_once_training(run_dir: Path, killed: list[int], timeout: float = 120.0) -> threading.Thread:
    """A thread that SIGKILLs one worker process once the run's curve has a window."""

    def target() -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not killed:
            try:
                children = multiprocessing.active_children()
            except RuntimeError:  # the trainer started a process meanwhile
                children = []
            if children and _curve_ends(run_dir):
                os.kill(children[0].pid, signal.SIGKILL)
                killed.append(children[0].pid)
            time.sleep(0.05)

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    return thread


@pytest.fixture
def short_weight_sync_wait(monkeypatch: pytest.MonkeyPatch) -> None:
    """TorchRL's wait for a collector worker's acknowledgement of new weights cut from 60 s to 3 s.

    The batched trainer looks for a dead worker before it sends new weights, but a worker
    killed just before that look (its exit not yet reaped: on busy cores, seconds after the
    SIGKILL) or after it is waited for until the timeout; only then does the collector
    report it dead. The same fault path, a minute sooner.
    """
    import torchrl.weight_update._shared as shared

    monkeypatch.setattr(shared, "WEIGHT_SYNC_TIMEOUT", 3.0)


@pytest.mark.usefixtures("short_weight_sync_wait")
@pytest.mark.parametrize("trainer", ["batched", pytest.param("a3c", marks=pytest.mark.slow)])
def test_a_killed_worker_is_restarted_and_training_goes_on(tmp_path, trainer: str) -> None:
    killed: list[int] = []
    thread = _kill_a_worker_once_training(tmp_path, killed)
    summary = train(_config(trainer, 400), tmp_path)
    thread.join()
    assert killed and summary["worker_restarts"] == 1
    assert summary["agent_steps"] >= 400
    ends = _curve_ends(tmp_path)  # killed after the first window: the restarted worker's windows continue it
    assert ends[:4] == [100, 200, 300, 400]


@pytest.mark.usefixtures("short_weight_sync_wait")
@pytest.mark.parametrize("trainer", ["batched", "a3c"])
def test_workers_dying_past_the_limit_stop_with_a_checkpoint(tmp_path, trainer: str) -> None:
    killed: list[int] = []
    thread = _kill_a_worker_once_training(tmp_path, killed)
    with pytest.raises(WorkerFailure, match="kept dying.*checkpoint at (\\d+) agent steps is intact"):
        train(_config(trainer, 100_000, max_worker_restarts=0), tmp_path)
    thread.join()
    saved = load_checkpoint(checkpoint_path(tmp_path))["counters"]
    assert saved["agent_steps"] >= 100 and saved["worker_restarts"] == 0
    assert multiprocessing.active_children() == []  # nothing left running


# ---------------------------------------------------------------- kill -9 and SIGTERM of the trainer
def _start_cli(run_dir: Path, *overrides: str) -> subprocess.Popen:
    log = (run_dir.parent / f"{run_dir.name}.log").open("ab")
    return subprocess.Popen([sys.executable, "-m", "navrl.cli.train", *CLI, *overrides, f"hydra.run.dir={run_dir}"],
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


def _wait_for(predicate, proc: subprocess.Popen, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert proc.poll() is None, f"the trainer exited early with {proc.returncode}"
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def _children(pid: int) -> list[int]:
    out: list[int] = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        out += [int(c) for c in (task / "children").read_text().split()]
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except FileNotFoundError:
        return False


def test_kill_9_then_the_same_command_resumes_the_same_curve(tmp_path) -> None:
    run = tmp_path / "run"
    proc = _start_cli(run, "trainer=batched", "trainer.total_steps=600")
    _wait_for(lambda: len(_curve_ends(run)) >= 3 and checkpoint_path(run).exists(), proc)
    children = _children(proc.pid)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    before = (run / "curve.csv").read_text().splitlines()
    ends = _curve_ends(run)
    saved = load_checkpoint(checkpoint_path(run))["counters"]["agent_steps"]  # intact after the kill
    # At most one checkpoint interval (plus the batch in flight) is lost.
    assert saved >= ends[-1] - 100 - 40
    deadline = time.monotonic() + 10
    while any(_alive(c) for c in children) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(c) for c in children), "worker processes outlived the trainer"

    # The same command again, in this process (the first start was a separate one, to be killed).
    with pytest.MonkeyPatch.context() as monkeypatch:
        monkeypatch.setattr(sys, "argv", ["navrl-train", *CLI, "trainer=batched", "trainer.total_steps=600",
                                          f"hydra.run.dir={run}"])
        navrl.cli.train.main()
    ends = _curve_ends(run)
    assert ends == list(range(100, 700, 100))  # contiguous: no window duplicated or missing
    after = (run / "curve.csv").read_text().splitlines()
    kept = [line for line, end in zip(before[1:], _curve_ends_of(before)) if end <= saved]
    assert after[1:1 + len(kept)] == kept  # the windows before the checkpoint are the same windows
    assert load_checkpoint(checkpoint_path(run))["counters"]["agent_steps"] == 600
    assert not list(checkpoint_path(run).parent.glob("*.tmp"))


def _curve_ends_of(lines: list[str]) -> list[int]:
    return [int(r["agent_steps"]) for r in csv.DictReader(lines)]


@pytest.mark.parametrize("trainer", ["batched", pytest.param("a3c", marks=pytest.mark.slow)])
def test_sigterm_to_the_job_checkpoints_and_exits_143(tmp_path, trainer: str) -> None:
    run = tmp_path / "run"
    proc = _start_cli(run, f"trainer={trainer}", "trainer.total_steps=100000")
    _wait_for(lambda: len(_curve_ends(run)) >= 2, proc)
    os.killpg(proc.pid, signal.SIGTERM)  # as Slurm does: every process of the job
    assert proc.wait(timeout=30) == 128 + signal.SIGTERM  # within Slurm's default KillWait
    log = (tmp_path / "run.log").read_text()
    assert "stopped by SIGTERM" in log and "Traceback" not in log
    counters = load_checkpoint(checkpoint_path(run))["counters"]
    assert counters["agent_steps"] >= _curve_ends(run)[-1]
    optimizer = "adam" if trainer == "batched" else "rmsprop"  # conf/trainer/*.yaml
    # The checkpoint resumes: model, optimiser, curve and RNG states load, and the run finishes at
    # its steps (training on after a resume: test_kill_9_then_the_same_command_resumes_the_same_curve).
    summary = train(_config(trainer, counters["agent_steps"], optimizer=optimizer), run)
    assert summary["agent_steps"] == counters["agent_steps"] and summary["updates"] == counters["updates"]


def test_sigint_in_process_raises_training_interrupted_with_a_checkpoint(tmp_path) -> None:
    def interrupt() -> None:
        while not _curve_ends(tmp_path):
            time.sleep(0.05)
        os.kill(os.getpid(), signal.SIGINT)

    # Python's default_int_handler, or SIG_IGN where the suite was started in the background
    before = signal.getsignal(signal.SIGINT)
    threading.Thread(target=interrupt, daemon=True).start()
    with pytest.raises(TrainingInterrupted) as info:
        train(_config("batched", 100_000), tmp_path)
    assert info.value.code == 128 + signal.SIGINT and info.value.checkpoint == checkpoint_path(tmp_path)
    assert load_checkpoint(info.value.checkpoint)["counters"]["agent_steps"] == info.value.agent_steps >= 100
    assert signal.getsignal(signal.SIGINT) is before  # handlers restored


# ---------------------------------------------------------------- disk
def test_unwritable_run_dir_fails_before_training_with_the_fix(tmp_path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(RunDirError, match="could not write .*train_config.json"):
        train(_config("batched", 100), blocker / "run")
    assert blocker.read_text() == "not a folder"


def _read_only(folder: Path):
    """Makes ``folder`` read-only (``chattr +i`` for root, who ignores modes); returns the undo, or skips."""
    if os.geteuid() != 0:
        folder.chmod(0o555)
        return lambda: folder.chmod(0o755)
    if shutil.which("chattr") and subprocess.run(["chattr", "+i", str(folder)], capture_output=True).returncode == 0:
        return lambda: subprocess.run(["chattr", "-i", str(folder)], check=True)
    pytest.skip("no way to make a folder read-only for root here")


def test_read_only_run_dir_fails_before_training_with_the_fix(tmp_path) -> None:
    run = tmp_path / "run"
    run.mkdir()
    undo = _read_only(run)
    try:
        with pytest.raises(RunDirError, match=r"could not write .*train_config.json: permission denied"):
            train(_config("batched", 100), run)
    finally:
        undo()


def test_a_checkpoint_folder_turned_read_only_keeps_the_previous_checkpoint(tmp_path, small_run, small_config) -> None:
    run = Path(shutil.copytree(small_run, tmp_path / "run"))  # 200 agent steps (tests/train/conftest.py)
    before = checkpoint_path(run).read_bytes()
    undo = _read_only(checkpoint_path(run).parent)
    try:
        with pytest.raises(RunDirError, match=r"could not write .*last.pt: permission denied.*previous version is unchanged"):
            train(small_config(240), run)
    finally:
        undo()
    assert checkpoint_path(run).read_bytes() == before
    assert load_checkpoint(checkpoint_path(run))["counters"]["agent_steps"] == 200


def test_a_full_disk_keeps_the_previous_checkpoint(tmp_path) -> None:
    """A write past the file-size limit (EFBIG, as a full disk's ENOSPC) fails clearly; last.pt stays."""
    script = textwrap.dedent(f"""
        import resource, torch
        from navrl.train import save_checkpoint
        from navrl.train.atomic import RunDirError
        from navrl.train.signals import GracefulStop
        agent = torch.nn.Linear(64, 64)
        opt = torch.optim.SGD(agent.parameters(), lr=0.1)
        path = {str(checkpoint_path(tmp_path))!r}
        save_checkpoint(path, agent=agent, optimizer=opt, counters={{"agent_steps": 1}}, curve={{}})
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, resource.RLIM_INFINITY))
        with GracefulStop():  # the trainer's: SIGXFSZ ignored, so the write fails instead of killing us
            try:
                save_checkpoint(path, agent=agent, optimizer=opt, counters={{"agent_steps": 2}}, curve={{}})
            except RunDirError as err:
                print("ERROR:", err)
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "ERROR:" in out.stdout and "larger than this process may write" in out.stdout and "unchanged" in out.stdout
    assert load_checkpoint(checkpoint_path(tmp_path))["counters"]["agent_steps"] == 1
    assert not list(checkpoint_path(tmp_path).parent.glob("*.tmp"))


def test_a_half_written_temporary_is_never_taken_for_a_checkpoint(tmp_path, small_run, small_config) -> None:
    mask = os.umask(0o022)
    os.umask(mask)
    for name in ("checkpoints/last.pt", "summary.json", "train_config.json"):
        assert (small_run / name).stat().st_mode & 0o777 == 0o666 & ~mask  # shared like any file, not 0600
    run = Path(shutil.copytree(small_run, tmp_path / "run"))  # 200 agent steps (tests/train/conftest.py)
    folder = checkpoint_path(run).parent
    (folder / ".last.pt.abc123.tmp").write_bytes(b"half a checkpoint")
    # The same command again: it resumes from last.pt (a finished run: it writes its end again).
    summary = train(small_config(200), run)
    assert (summary["agent_steps"], summary["updates"]) == (200, 5) and not list(folder.glob("*.tmp"))
    assert load_checkpoint(checkpoint_path(run))["counters"]["agent_steps"] == 200


def test_corrupt_checkpoint_is_an_error_and_stays_on_disk(tmp_path, small_run, small_config) -> None:
    run = Path(shutil.copytree(small_run, tmp_path / "run"))
    path = checkpoint_path(run)
    path.write_bytes(path.read_bytes()[:1000])
    damaged = path.read_bytes()
    with pytest.raises(CheckpointError, match="corrupt"):
        train(small_config(240), run)
    assert path.read_bytes() == damaged  # nothing overwritten: the user decides what to do with it


def test_checkpoints_cannot_run_code(tmp_path) -> None:
    marker = tmp_path / "ran"

    class Payload:
        def __reduce__(self):
            return (Path.touch, (marker,))

    path = tmp_path / "evil.pt"
    torch.save({"format": "navrl-checkpoint-1", "model": Payload()}, path)
    with pytest.raises(CheckpointError):
        load_checkpoint(path)
    assert not marker.exists()
