"""Run a fuzz campaign and print the problem classes.

From the ``tests`` directory::

    python -m fuzz --cases 3000 --seed 1 --jobs 2 --out /tmp/fuzz.jsonl

Each job is a separate process that runs every ``jobs``-th case (each case in
its own bounded, forked child); the records of all cases go to ``--out`` as
JSON lines and the summary to standard output.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import subprocess
import sys
import time


def _shard(args):
    from fuzz.generator import make_case
    from fuzz.oracle import classify
    from fuzz.runner import preload, run_case

    preload()  # imported once, inherited by every forked case

    k, j = (int(x) for x in args.shard.split("/"))
    with open(args.out, "w", encoding="utf-8") as fh:
        for i in range(args.start + k, args.start + args.cases, j):
            case = make_case(args.seed, i, args.report_every)
            out = run_case(case, time_limit=args.time_limit)
            problems = classify(case, out)
            rec = {
                "index": i, "case": case.describe(), "expect": case.expect,
                "code": out.code, "killed": out.killed,
                "seconds": round(out.seconds, 3), "max_rss_mb": round(out.max_rss_mb),
                "problems": problems,
                "stderr": out.stderr.strip().splitlines()[-3:],
            }
            fh.write(json.dumps(rec) + "\n")
            fh.flush()


def _summary(records):
    counts = collections.Counter()
    examples = collections.defaultdict(list)
    for r in records:
        classes = sorted({p[0] for p in r["problems"]})
        for c in classes:
            counts[c] += 1
            if len(examples[c]) < 6:
                detail = next(p[1] for p in r["problems"] if p[0] == c)
                examples[c].append(f"{r['case']}\n      -> {detail}")
    n = len(records)
    exit0 = sum(r["code"] == 0 for r in records)
    exit2 = sum(r["code"] == 2 for r in records)
    slow = max(records, key=lambda r: r["seconds"]) if records else None
    print(f"runs {n}: exit 0 {exit0}, exit 2 {exit2}, "
          f"other/killed {n - exit0 - exit2}; cases with a problem "
          f"{sum(bool(r['problems']) for r in records)}")
    if slow:
        print(f"slowest {slow['seconds']:.1f} s, largest rss "
              f"{max(r['max_rss_mb'] for r in records)} MB")
    for c, k in counts.most_common():
        print(f"  {c}: {k}")
        for e in examples[c]:
            print(f"    {e}")


def main(argv=None):
    """Command line of the campaign."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", type=int, default=1000)
    p.add_argument("--start", type=int, default=0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--time-limit", type=float, default=30.0)
    p.add_argument("--report-every", type=int, default=4)
    p.add_argument("--out", default="fuzz.jsonl")
    p.add_argument("--shard", default=None, help=argparse.SUPPRESS)
    p.add_argument("--summary-only", action="store_true",
                   help="Only summarise an existing --out file.")
    args = p.parse_args(argv)
    if args.shard:
        _shard(args)
        return
    if not args.summary_only:
        start = time.monotonic()
        procs = []
        for k in range(args.jobs):
            cmd = [sys.executable, "-m", "fuzz", "--cases", str(args.cases),
                   "--start", str(args.start), "--seed", str(args.seed),
                   "--time-limit", str(args.time_limit),
                   "--report-every", str(args.report_every),
                   "--out", f"{args.out}.{k}", "--shard", f"{k}/{args.jobs}"]
            procs.append(subprocess.Popen(cmd, env={**os.environ,
                                                    "OPENBLAS_NUM_THREADS": "1"}))
        for pr in procs:
            pr.wait()
        with open(args.out, "w", encoding="utf-8") as fh:
            for k in range(args.jobs):
                with open(f"{args.out}.{k}", encoding="utf-8") as part:
                    fh.write(part.read())
                os.unlink(f"{args.out}.{k}")
        print(f"{args.cases} cases in {time.monotonic() - start:.0f} s")
    with open(args.out, encoding="utf-8") as fh:
        records = sorted((json.loads(ln) for ln in fh), key=lambda r: r["index"])
    _summary(records)


if __name__ == "__main__":
    main()
