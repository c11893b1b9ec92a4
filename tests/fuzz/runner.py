"""Run one fuzz case in a forked child with bounded memory and time.

The child inherits the imported package (no start-up cost), limits its
address space with ``resource.setrlimit`` to a fixed margin above what the
parent already maps, sends its standard output and error to files, resets
the warning filters to the interpreter's defaults (so a leaked RuntimeWarning
shows on stderr as it would for a user) and calls ``drivetrain.cli.main``.
The parent kills it when the wall-clock bound passes.
"""

from __future__ import annotations

import os
import resource
import signal
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

#: Address space a case may add to what the parent maps. [bytes]
MEMORY_MARGIN = 1 << 30
#: Wall-clock bound of one case. [s]
TIME_LIMIT = 30.0


@dataclass
class Outcome:
    """What one run did."""

    code: int | None  # exit status; None when killed
    stdout: str
    stderr: str
    seconds: float
    max_rss_mb: float
    killed: str = ""  # 'timeout', 'memory' or ''
    files: tuple[str, ...] = ()  # files left in the output directory
    report_path: str = ""
    input_path: str = ""
    report_text: str = ""


#: Modules every case needs, imported once in the parent so that no forked
#: case pays for them (numpy, scipy, pydantic, matplotlib, the commands).
PRELOAD = (
    "numpy", "scipy.integrate", "scipy.interpolate", "scipy.optimize", "pydantic",
    "rich.console", "rich.table", "rich.progress", "tomli_w", "jinja2", "matplotlib",
    "drivetrain.cli", "drivetrain.cli.design", "drivetrain.cli.gears",
    "drivetrain.cli.planetary", "drivetrain.cli.clutch", "drivetrain.cli.simulate",
    "drivetrain.cli.simulate_accel", "drivetrain.cli.simulate_launch",
    "drivetrain.io.vehicle", "drivetrain.io.launch", "drivetrain.io.clutch",
    "drivetrain.io.gears", "drivetrain.workflows.ratio_design",
    "drivetrain.workflows.performance", "drivetrain.workflows.engagement",
    "drivetrain.workflows.tooth_design", "drivetrain.workflows.clutch_design",
    "drivetrain.report.html", "drivetrain.report.design", "drivetrain.report.gears",
    "drivetrain.report.clutch", "drivetrain.report.performance",
    "drivetrain.report.engagement", "drivetrain.plotting",
)


def preload():
    """Import :data:`PRELOAD` (matplotlib with the Agg backend); missing ones skip.

    Also compiles the single-shift kernel (``two_clutch_kernel.warm_up``).
    """
    import importlib

    os.environ.setdefault("MPLBACKEND", "Agg")
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:
            pass
    try:
        import matplotlib.pyplot  # noqa: F401
    except ImportError:
        pass
    try:  # the compiled single-shift kernel: compiled (or loaded) once, not per case
        from drivetrain.dynamics.two_clutch_kernel import warm_up

        warm_up()
    except Exception:  # numba absent: the shift cases run on solve_ivp
        pass


def _vm_size() -> int:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    return 0


def _child(argv, out_path, err_path, mem_limit, cpu_limit, cwd):  # pragma: no cover
    code = 1
    try:
        os.setsid()
        resource.setrlimit(resource.RLIMIT_AS, (mem_limit, mem_limit))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_limit, cpu_limit + 2))
        os.nice(5)
        os.chdir(cwd)
        fo = os.open(out_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        fe = os.open(err_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        os.dup2(fo, 1)
        os.dup2(fe, 2)
        sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
        sys.stderr = open(2, "w", encoding="utf-8", closefd=False)
        import warnings

        warnings.resetwarnings()  # the interpreter's own defaults
        warnings.simplefilter("default")
        for cat in (DeprecationWarning, PendingDeprecationWarning, ImportWarning,
                    ResourceWarning):
            warnings.simplefilter("ignore", cat)
        from drivetrain.cli import main

        try:
            main(argv)
            code = 0
        except SystemExit as exc:
            c = exc.code
            code = 0 if c is None else (c if isinstance(c, int) else 1)
        except MemoryError:
            sys.stderr.write("MemoryError (address-space limit)\n")
            code = 137
        except BaseException:
            traceback.print_exc()
            code = 1
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(code)


def run_argv(argv, workdir, time_limit=TIME_LIMIT, memory_margin=MEMORY_MARGIN):
    """Run ``drivetrain <argv>`` in a bounded child; returns an :class:`Outcome`."""
    workdir = Path(workdir)
    out_path, err_path = workdir / ".stdout", workdir / ".stderr"
    mem_limit = _vm_size() + memory_margin
    cpu_limit = int(time_limit) + 5
    start = time.monotonic()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        _child(argv, str(out_path), str(err_path), mem_limit, cpu_limit, str(workdir))
    killed = ""
    status, usage = None, None
    while True:
        wpid, st, ru = os.wait4(pid, os.WNOHANG)
        if wpid:
            status, usage = st, ru
            break
        if time.monotonic() - start > time_limit:
            try:
                os.killpg(pid, signal.SIGKILL)
            except ProcessLookupError:
                os.kill(pid, signal.SIGKILL)
            _, status, usage = os.wait4(pid, 0)
            killed = "timeout"
            break
        time.sleep(0.005)
    seconds = time.monotonic() - start
    code = None
    if os.WIFEXITED(status):
        code = os.WEXITSTATUS(status)
        if code == 137:
            killed, code = "memory", None
    elif os.WIFSIGNALED(status) and not killed:
        sig = os.WTERMSIG(status)
        killed = "timeout" if sig == signal.SIGXCPU else f"signal {sig}"
    stdout = out_path.read_text("utf-8", "replace") if out_path.exists() else ""
    stderr = err_path.read_text("utf-8", "replace") if err_path.exists() else ""
    return Outcome(code=code, stdout=stdout, stderr=stderr, seconds=seconds,
                   max_rss_mb=usage.ru_maxrss / 1024 if usage else 0.0, killed=killed)


def run_case(case, root=None, time_limit=TIME_LIMIT, memory_margin=MEMORY_MARGIN):
    """Write the case's file into a fresh directory and run its command there."""
    with tempfile.TemporaryDirectory(prefix="fuzz-", dir=root) as tmp:
        tmp = Path(tmp)
        inp = tmp / "in"
        inp.mkdir()
        path = inp / case.filename
        path.write_bytes(case.content)
        out_dir = tmp / "out"
        out_dir.mkdir()
        report = out_dir / "report.html"
        argv = [a.replace("{f}", str(path)).replace("{o}", str(report))
                for a in case.argv]
        outcome = run_argv(argv, out_dir, time_limit, memory_margin)
        files = sorted(p.name for p in out_dir.iterdir()
                       if p.name not in (".stdout", ".stderr"))
        outcome.files = tuple(files)
        outcome.input_path = str(path)
        outcome.report_path = str(report)
        if report.exists():
            outcome.report_text = report.read_text("utf-8", "replace")
        return outcome
