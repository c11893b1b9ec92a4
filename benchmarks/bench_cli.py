"""Wall time of ``drivetrain design`` as a whole process (issue 10).

Run: ``python benchmarks/bench_cli.py [--quick] [--repeat R]``. Runs the main
job the README starts with -- ``drivetrain design`` on the default car, with
its HTML report -- as a new process >= 5 times (after one untimed run that
warms the file cache) and prints the median wall time, beside the same
command without the report, ``drivetrain examples`` and the bare interpreter
and import times that bound it from below. Target: <= 1.5 s (median). The
console script of the running interpreter's environment is used, else
``python -m drivetrain``; the report goes to a temporary folder.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

import _bench


def command():
    """The ``drivetrain`` console script next to this interpreter, else ``-m``."""
    exe = Path(sys.executable).with_name("drivetrain")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("drivetrain")
    return [found] if found else [sys.executable, "-m", "drivetrain"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="the target row only")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    cmd = command()
    summ = _bench.Summary("bench_cli summary (whole processes, median wall time)")
    with tempfile.TemporaryDirectory() as tmp:
        report = str(Path(tmp) / "report.html")
        rows = [("drivetrain design (with report)", [*cmd, "design", "-o", report],
                 "<= 1.5 s")]
        if not a.quick:
            py = sys.executable
            rows += [
                ("drivetrain design --no-report", [*cmd, "design", "--no-report"], ""),
                ("drivetrain examples", [*cmd, "examples"], ""),
                ("python -c 'import drivetrain.cli'", [py, "-c", "import drivetrain.cli"],
                 ""),
                ("python -c pass", [py, "-c", "pass"], ""),
            ]
        for label, argv_, target in rows:
            t = _bench.process_wall(argv_, repeat=rep)
            print(f"{label}: {t.median:.3f} s (median of {len(t.times)}, range "
                  f"{t.low:.3f}–{t.high:.3f} s)")
            summ.add(label, t.median, "s", target,
                     (t.median <= 1.5) if target else None)
        size = Path(report).stat().st_size
        print(f"report size {size / 1e3:.0f} kB")
    summ.print()


if __name__ == "__main__":
    main()
