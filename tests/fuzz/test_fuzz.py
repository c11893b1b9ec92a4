"""Every command on mutated copies of every example file: exit 2 with one line
naming the file, or exit 0 with finite, plausible output — never a traceback,
never a run above the memory or time bound, never a file written on error.

CI runs a seeded sample (:data:`CI_CASES` cases); ``--fuzz-all`` runs
:data:`ALL_CASES`, ``--fuzz-cases N`` / ``--fuzz-seed S`` choose others. Each case
runs in a forked child limited to :data:`~fuzz.runner.MEMORY_MARGIN` of extra
address space and :data:`TIME_LIMIT` seconds.
"""

import pytest

from fuzz.generator import make_case
from fuzz.oracle import HARD, classify
from fuzz.runner import preload, run_case

CI_SEED = 11
CI_CASES = 220
ALL_CASES = 4000
#: Every this-many-th CI case builds an HTML report (slow); the full run: every 4th.
CI_REPORT_EVERY = 12
TIME_LIMIT = 20.0


def pytest_generate_tests(metafunc):
    if "fuzz_index" not in metafunc.fixturenames:
        return
    cfg = metafunc.config
    n = cfg.getoption("--fuzz-cases") or (
        ALL_CASES if cfg.getoption("--fuzz-all") else CI_CASES)
    metafunc.parametrize("fuzz_index", range(n))


@pytest.fixture(scope="module")
def fuzz_setup(request):
    preload()  # imported once; every forked case inherits the modules

    cfg = request.config
    seed = cfg.getoption("--fuzz-seed")
    full = cfg.getoption("--fuzz-all") or cfg.getoption("--fuzz-cases")
    return (CI_SEED if seed is None else seed), (4 if full else CI_REPORT_EVERY)


def test_fuzz_case(fuzz_index, fuzz_setup, tmp_path):
    seed, report_every = fuzz_setup
    case = make_case(seed, fuzz_index, report_every)
    out = run_case(case, root=tmp_path, time_limit=TIME_LIMIT)
    problems = [p for p in classify(case, out) if p[0] in HARD]
    assert not problems, (
        f"{case.describe()}\n  problems: {problems}\n  exit {out.code}, "
        f"{out.seconds:.1f} s\n  stderr: {out.stderr.strip()[-600:]}")
