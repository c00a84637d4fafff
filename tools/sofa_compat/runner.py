"""Runs `flexgraph check`, then `flexgraph run`, on one scene, bounded.

Each command runs in its own process group under a wall-clock timeout and an
address-space limit (RLIMIT_AS), so that a scene that hangs or allocates
without bound is classified, not suffered. The limit is set in the child
between fork and exec (preexec_fn); the commands are started from worker
processes that run no other thread, where preexec_fn is safe.
"""

import os
import resource
import signal
import subprocess
import tempfile
from dataclasses import dataclass

from . import messages as m


@dataclass(frozen=True)
class Settings:
    flexgraph: str  # the program
    root: str  # the measured folder (absolute)
    steps: int
    timeout: float  # seconds, for each command
    memory_bytes: int


@dataclass(frozen=True)
class SceneResult:
    scene: str  # relative to the measured folder
    loads: bool  # `flexgraph check` passed
    runs: bool  # `flexgraph run --steps N` passed
    stage: str  # where it stopped: "check", "run", or "" when it runs
    blockers: tuple  # sorted, distinct Blockers
    first_error: str  # the first error line, as the report shows it


@dataclass(frozen=True)
class _Finished:
    returncode: int
    output: str
    timed_out: bool


def _limit_memory(memory_bytes):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))

    return apply


def _execute(argv, settings, cwd):
    process = subprocess.Popen(
        argv,
        cwd=cwd,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        start_new_session=True,
        preexec_fn=_limit_memory(settings.memory_bytes),
    )
    try:
        output, _ = process.communicate(timeout=settings.timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        output, _ = process.communicate()
        timed_out = True
    except BaseException:  # Ctrl-C: the command has its own session, so it did not get the signal
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        raise
    return _Finished(process.returncode, output.decode("utf-8", errors="replace"), timed_out)


class _Shortener:
    """Absolute paths in messages, made relative to the measured folder (its
    parent written ".."); the temporary output folder written OUTPUT."""

    def __init__(self, root, output_folder):
        self.replacements = [(output_folder.rstrip("/") + "/", "OUTPUT/"), (output_folder.rstrip("/"), "OUTPUT")]
        self.replacements += [(root.rstrip("/") + "/", ""), (os.path.dirname(root.rstrip("/")) + "/", "../")]

    def __call__(self, text):
        for old, new in self.replacements:
            text = text.replace(old, new)
        return text


def _failure(finished, stage, settings, shorten):
    """The blockers and first error line of a command that failed."""
    if finished.timed_out:
        return (m.Blocker(m.HANG, f"{stage}: no end after {settings.timeout:g} s"),), ""
    errors = m.error_lines(finished.output)
    first = ""
    if errors:
        e = errors[0]
        first = shorten(": ".join(part for part in (e.where, e.path, e.message) if part))
    blockers = {m.classify(e, settings.root, shorten) for e in errors}
    if finished.returncode < 0:
        name = signal.Signals(-finished.returncode).name
        memory = "bad_alloc" in finished.output
        blockers.add(m.Blocker(m.MEMORY if memory else m.CRASH, f"{stage}: {name}"))
        first = first or _last_line(finished.output, shorten)
    elif not errors:
        text = _last_line(finished.output, shorten)
        blockers.add(m.Blocker(m.OTHER, f"{stage}: exit code {finished.returncode} with no error line: {text}"))
    return tuple(sorted(blockers)), first


def _last_line(output, shorten):
    lines = [line for line in output.splitlines() if line.strip()]
    return shorten(lines[-1]) if lines else "(no output)"


def evaluate(scene, settings):
    """Checks, then runs, one scene (a path relative to settings.root)."""
    path = os.path.join(settings.root, scene)
    with tempfile.TemporaryDirectory(prefix="sofa-compat-") as work:
        shorten = _Shortener(settings.root, work)
        check = _execute([settings.flexgraph, "check", "--quiet", path], settings, work)
        if check.returncode != 0 or check.timed_out:
            blockers, first = _failure(check, "check", settings, shorten)
            return SceneResult(scene, False, False, "check", blockers, first)
        output = os.path.join(work, "output")
        run = _execute(
            [settings.flexgraph, "run", "--quiet", path, "--steps", str(settings.steps), "--output", output],
            settings,
            work,
        )
        if run.returncode != 0 or run.timed_out:
            blockers, first = _failure(run, "run", settings, shorten)
            return SceneResult(scene, True, False, "run", blockers, first)
        return SceneResult(scene, True, True, "", (), "")
