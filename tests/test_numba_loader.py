"""The one loader of compiled kernel modules (drivetrain._numba).

DRIVETRAIN_NUMBA=0 gives the numpy path (the converter matching with
``compiled=True`` then runs its numpy definition); with numba the kernel
module is loaded once and used; a module that fails to import or warm up
leaves the numpy path with the reason kept.
"""

import importlib
import importlib.util
import subprocess
import sys

import numpy as np
import pytest

from drivetrain import _converter_match as cm
from drivetrain import _numba, library
from drivetrain import converter as tc

HAVE_NUMBA = importlib.util.find_spec("numba") is not None
needs_numba = pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")


@pytest.mark.parametrize("value", ["0", "no", "False", " off "])
def test_the_environment_switches_numba_off(monkeypatch, value):
    monkeypatch.setenv("DRIVETRAIN_NUMBA", value)
    assert not _numba.enabled() and not _numba.available()
    loader = _numba.KernelLoader("drivetrain._converter_kernels")
    assert loader() is None
    assert cm._kernels() is None


@pytest.mark.parametrize("value", ["1", "yes", ""])
def test_other_values_leave_it_on(monkeypatch, value):
    monkeypatch.setenv("DRIVETRAIN_NUMBA", value)
    assert _numba.enabled()
    assert _numba.available() == HAVE_NUMBA


def test_a_failing_module_leaves_the_numpy_path_with_the_reason(monkeypatch):
    monkeypatch.delenv("DRIVETRAIN_NUMBA", raising=False)
    calls = []

    def broken():
        calls.append(1)
        raise RuntimeError("cannot compile")

    loader = _numba.KernelLoader(broken)
    assert loader() is None and loader() is None
    assert calls == ([1] if HAVE_NUMBA else [])  # tried once, and only with numba
    assert loader.error is not None
    if HAVE_NUMBA:
        assert loader.error == "RuntimeError: cannot compile"
        assert "unavailable (RuntimeError: cannot compile)" in repr(loader)


@needs_numba
def test_a_loader_imports_its_module_once(monkeypatch):
    monkeypatch.delenv("DRIVETRAIN_NUMBA", raising=False)
    made = []

    def make():
        import types

        made.append(1)
        return types.SimpleNamespace(name="kernels")

    loader = _numba.KernelLoader(make)
    assert "not loaded" in repr(loader)
    first = loader()
    assert first is loader() and first.name == "kernels" and made == [1]
    # switched off after loading: None, and on again: the same module
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    assert loader() is None
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    assert loader() is first and made == [1]


@needs_numba
def test_njit_compiles_with_the_package_options():
    import numba

    def reciprocal(x):
        return 1.0 / x

    kernel = _numba.njit(reciprocal)
    assert isinstance(kernel, numba.core.registry.CPUDispatcher)
    assert type(kernel._cache).__name__ == "FunctionCache"  # cache=True: kept on disk
    assert kernel.targetoptions["error_model"] == "numpy"
    assert kernel(0.0) == np.inf  # error_model="numpy": no ZeroDivisionError
    assert type(_numba.njit(cache=False)(reciprocal)._cache).__name__ == "NullCache"
    assert _numba.njit(fastmath=True)(lambda x: x + 1.0)(1.0) == 2.0


def test_import_drivetrain_does_not_import_numba():
    code = ("import sys, drivetrain, drivetrain._numba, drivetrain._converter_match; "
            "print('numba' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


def _match_case():
    ch = library.converter("passenger_car_4speed_automatic").characteristic
    eng = library.default_engine()
    rng = np.random.default_rng(3)
    w_t = rng.uniform(0.0, 500.0, 200)
    theta = rng.uniform(0.2, 1.0, 200)
    return tc.EngineMatch(ch, eng.torque, "linear"), w_t, theta, eng


def _uses_kernel(monkeypatch, match, w_t, theta, eng):
    calls = []
    real = cm._fast_roots

    def spy(*args, **kwargs):
        out = real(*args, **kwargs)
        calls.append(out is not None)
        return out

    monkeypatch.setattr(cm, "_fast_roots", spy)
    point = match(w_t, theta, eng.idle_speed, eng.max_speed, compiled=True)
    monkeypatch.setattr(cm, "_fast_roots", real)
    return point, calls


def test_numba_off_runs_the_numpy_matching(monkeypatch):
    match, w_t, theta, eng = _match_case()
    ref = match(w_t, theta, eng.idle_speed, eng.max_speed, compiled=False)
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    got, calls = _uses_kernel(monkeypatch, match, w_t, theta, eng)
    assert calls and not any(calls)  # asked for the kernel, got the numpy path
    np.testing.assert_array_equal(got.status, ref.status)
    ok = ref.feasible
    assert ok.sum() > 50
    # compiled=True skips the bracket narrowing of small calls: the same roots
    # to the speed tolerance
    np.testing.assert_allclose(got.pump_speed[ok], ref.pump_speed[ok], rtol=0, atol=1e-9)


@needs_numba
def test_with_numba_the_kernel_runs_the_matching(monkeypatch):
    monkeypatch.delenv("DRIVETRAIN_NUMBA", raising=False)
    match, w_t, theta, eng = _match_case()
    ref = match(w_t, theta, eng.idle_speed, eng.max_speed, compiled=False)
    got, calls = _uses_kernel(monkeypatch, match, w_t, theta, eng)
    assert calls and all(calls)
    assert cm._kernels() is sys.modules["drivetrain._converter_kernels"]
    np.testing.assert_array_equal(got.status, ref.status)
    ok = ref.feasible
    assert ok.sum() > 50
    np.testing.assert_allclose(got.pump_speed[ok], ref.pump_speed[ok], rtol=0, atol=1e-9)


def test_refresh_cache_drops_a_group_whose_sources_changed(tmp_path, monkeypatch):
    """numba checks a cached function against its own file only: when a module
    the group's kernels call changes, the cache files of the whole group go
    (the next load compiles again); unchanged sources keep them."""
    from drivetrain._numba import refresh_cache

    pkg = tmp_path / "kpkg"
    (pkg / "__pycache__").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "callee.py").write_text("def f(x):\n    return x + 1\n")
    (pkg / "caller.py").write_text("from kpkg.callee import f\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    group = ("kpkg.caller", "kpkg.callee")

    def cached():
        return sorted(p.name for p in (pkg / "__pycache__").glob("*.nb?"))

    def fake_cache():
        for name in ("caller.run-1.py311.nbi", "caller.run-1.py311.1.nbc",
                     "callee.f-1.py311.nbi", "other.g-1.py311.nbi"):
            (pkg / "__pycache__" / name).write_text("x")

    fake_cache()
    assert refresh_cache(group)                 # no stamp yet: dropped
    assert cached() == ["other.g-1.py311.nbi"]  # only the group's files go
    fake_cache()
    assert not refresh_cache(group)             # sources unchanged: kept
    assert len(cached()) == 4
    (pkg / "callee.py").write_text("def f(x):\n    return x + 2\n")
    assert refresh_cache(group)                 # the callee changed: all dropped
    assert cached() == ["other.g-1.py311.nbi"]
    assert not refresh_cache(group)
    assert not refresh_cache(("kpkg.missing",))  # nothing to hash: nothing done


def test_package_kernel_groups_name_the_modules_they_compile_from():
    from drivetrain.dynamics import two_clutch
    from drivetrain.performance import _fast

    for loader in (_fast._kernels, two_clutch._kernel):
        for name in loader.depends:
            assert importlib.util.find_spec(name) is not None, name
    assert "drivetrain.performance._kernels" in _fast._kernels.depends
    assert "drivetrain.dynamics.two_clutch_mechanics" in two_clutch._kernel.depends


@needs_numba
@pytest.mark.parametrize("owner", ["drivetrain.performance._fast",
                                   "drivetrain._converter_match",
                                   "drivetrain.dynamics.two_clutch"])
def test_every_kernel_module_of_the_package_loads_where_numba_is(monkeypatch, owner):
    """With numba installed every loader of the package loads its kernels: a
    kernel module that fails to import or compile would otherwise turn the
    compiled path off quietly (and the tests of it into skips)."""
    monkeypatch.delenv("DRIVETRAIN_NUMBA", raising=False)
    mod = importlib.import_module(owner)
    loader = getattr(mod, "_kernels", None) or mod._kernel
    assert loader() is not None, loader.error


@needs_numba
def test_a_slow_load_says_that_numba_is_compiling(monkeypatch, caplog):
    """A load still running after SLOW_LOAD_NOTICE seconds (numba compiling
    on the first use after an install) is announced once, at INFO on the
    loader's logger; a quick one (loaded from numba's cache) is not."""
    import logging
    import time

    monkeypatch.delenv("DRIVETRAIN_NUMBA", raising=False)
    monkeypatch.setattr(_numba, "SLOW_LOAD_NOTICE", 0.05)
    monkeypatch.setitem(_numba._NOTICE, "given", False)

    def slow():
        time.sleep(0.4)
        return "kernels"

    def quick():
        return "kernels"

    monkeypatch.setattr(_numba, "notice_hook", None)
    with caplog.at_level(logging.INFO, logger="drivetrain._numba"):
        assert _numba.KernelLoader(quick)() == "kernels"
        time.sleep(0.15)
        assert not caplog.records
        assert _numba.KernelLoader(slow)() == "kernels"
        assert _numba.KernelLoader(slow)() == "kernels"     # another slow group
    notes = [r.getMessage() for r in caplog.records]
    assert len(notes) == 1 and "the first use after an install compiles" in notes[0]


def test_the_command_line_shows_the_notice_on_stderr(monkeypatch, capsys):
    """``drivetrain`` prints the notice as one ``note:`` line on stderr
    (stdout stays the command's, e.g. its JSON) and puts the hook back."""
    from drivetrain import cli

    monkeypatch.setitem(_numba._NOTICE, "given", False)

    def command(argv):
        _numba._slow_load_notice()
        _numba._slow_load_notice()              # once per process

    monkeypatch.setattr(cli, "_main_warned", command)
    before = _numba.notice_hook
    cli.main([])
    out, err = capsys.readouterr()
    assert out == ""
    assert err == f"note: {_numba.NOTICE_TEXT}\n"
    assert _numba.notice_hook is before
