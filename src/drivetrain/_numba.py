"""Optional numba: the one loader of the package's compiled kernel modules.

numba is an optional dependency (the extra ``drivetrain[fast]``). Modules of
kernels (``@njit`` functions) import it at their top and are themselves
imported only here, lazily, at the first call that can use them -- never on
``import drivetrain``. A :class:`KernelLoader` does that once and remembers
the outcome; without numba, when the kernels fail to import or compile, or
with the environment variable ``DRIVETRAIN_NUMBA=0`` (also ``no``, ``false``,
``off``; read at every call) it returns None and the caller runs its numpy
definition. :func:`njit` is numba's decorator with the package's options:
``cache=True`` (compiled code kept on disk, so later processes load it instead
of compiling again) and ``error_model="numpy"`` (a division by zero gives
inf/NaN as in numpy, without an exception check per division).

Examples
--------
>>> loader = KernelLoader("drivetrain._converter_kernels")
>>> loader
KernelLoader('drivetrain._converter_kernels': not loaded)
"""

from __future__ import annotations

import glob
import hashlib
import importlib
import importlib.util
import os
import threading

__all__ = ["DISABLED", "KernelLoader", "available", "enabled", "njit", "refresh_cache"]

#: values of DRIVETRAIN_NUMBA that switch the compiled kernels off
DISABLED = ("0", "no", "false", "off")
#: options of every compiled kernel (see the module docstring)
NJIT_OPTIONS = {"cache": True, "error_model": "numpy"}

_NUMBA: dict = {"tried": False, "module": None, "error": None}

#: seconds a load may take before the notice that numba is compiling
SLOW_LOAD_NOTICE = 2.0
#: called with the notice's text where set (the command line prints it on
#: stderr); else the notice is an INFO record of this module's logger
notice_hook = None
#: the notice is given once per process, whichever kernel group is slow
_NOTICE = {"given": False}
NOTICE_TEXT = ("loading the numba kernels: the first use after an install compiles them "
               "(a minute or two, once; cached on disk afterwards); the results do not "
               "depend on it")


def _slow_load_notice():
    if _NOTICE["given"]:
        return
    _NOTICE["given"] = True
    hook = notice_hook
    if hook is not None:
        hook(NOTICE_TEXT)
        return
    import logging  # (not at import: the package's import stays light)

    logging.getLogger(__name__).info(NOTICE_TEXT)


def enabled() -> bool:
    """False when the environment variable ``DRIVETRAIN_NUMBA`` switches numba off."""
    return os.environ.get("DRIVETRAIN_NUMBA", "1").strip().lower() not in DISABLED


def _numba():
    if not _NUMBA["tried"]:
        _NUMBA["tried"] = True
        try:
            import numba
        except Exception as exc:  # absent, or broken (a numpy it does not support)
            _NUMBA["error"] = f"{type(exc).__name__}: {exc}"
        else:
            _NUMBA["module"] = numba
    return _NUMBA["module"]


def available() -> bool:
    """True when numba is enabled (:func:`enabled`) and imports."""
    return enabled() and _numba() is not None


def njit(func=None, **options):
    """numba's ``njit`` with :data:`NJIT_OPTIONS` (for kernel modules only).

    ``@njit`` or ``@njit(fastmath=True)``; `options` add to or override the
    defaults. Imports numba: use it in modules that :class:`KernelLoader` loads.
    """
    import numba

    jit = numba.njit(**{**NJIT_OPTIONS, **options})
    return jit if func is None else jit(func)


class KernelLoader:
    """A module of compiled kernels, imported (and warmed up) at the first call.

    Parameters
    ----------
    module : str or callable
        The kernel module's dotted name, or a callable without arguments that
        imports it, compiles what it needs and returns it (so that a failure
        to compile shows at the first call, not in the middle of a run).
    depends : tuple of str
        The modules whose functions the kernels compile or call (dotted
        names; with `module` as a name, it counts too): numba's disk cache
        knows only a function's own source file, so a cached kernel would
        keep the old code of a function it calls from another file that has
        changed; :func:`refresh_cache` drops the group's cache first.

    Calling the loader returns the module, or None where the numpy path must
    run: numba switched off (:func:`enabled`, checked at every call), absent,
    or the import or warm-up failed (:attr:`error` says why; tried once).
    """

    def __init__(self, module, depends=()):
        self._source = module
        self.depends = tuple(depends)
        self._module = None
        self._tried = False
        self._lock = threading.Lock()
        self.error: str | None = None

    def __call__(self):
        if not enabled():
            return None
        if not self._tried:
            with self._lock:
                if not self._tried:
                    self._load()
                    self._tried = True
        return self._module

    def _load(self):
        if _numba() is None:
            self.error = _NUMBA["error"]
            return
        # loading from numba's disk cache takes well under a second; compiling
        # (the first use after an install or a change) up to a minute or two:
        # say so, once, if the load is still running after SLOW_LOAD_NOTICE
        notice = threading.Timer(SLOW_LOAD_NOTICE, _slow_load_notice)
        notice.daemon = True
        notice.start()
        try:
            source = self._source
            refresh_cache(((source,) if isinstance(source, str) else ()) + self.depends)
            self._module = (importlib.import_module(source) if isinstance(source, str)
                            else source())
        except Exception as exc:  # numba broken for these kernels: numpy path
            self.error = f"{type(exc).__name__}: {exc}"
        finally:
            notice.cancel()

    def __repr__(self) -> str:
        name = self._source if isinstance(self._source, str) else getattr(
            self._source, "__qualname__", repr(self._source))
        state = ("not loaded" if not self._tried else
                 "loaded" if self._module is not None else f"unavailable ({self.error})")
        return f"KernelLoader({name!r}: {state})"


def _origin(name):
    try:
        spec = importlib.util.find_spec(name)
    except (ImportError, ValueError):
        return None
    return spec.origin if spec is not None and spec.origin else None


def refresh_cache(modules) -> bool:
    """Drop the on-disk numba cache of a group of modules if any of their
    sources changed since it was written.

    numba checks a cached function against its own source file only, not
    against the functions it calls or inlines from other files: after an
    edit (or a ``git checkout``) of one module of the group, the cached
    kernels of the others would run the old code. The group's sources are
    hashed (contents, not times) and the hash kept beside the cache
    (``__pycache__/numba-<hash of the names>.stamp`` next to the first
    module); where it differs, the cache files (``*.nbi``, ``*.nbc``) of every
    module of the group in its ``__pycache__`` are removed, so that they
    compile again. Best effort: an unwritable folder (numba then caches
    elsewhere) is left alone.

    Parameters
    ----------
    modules : sequence of str
        Dotted module names.

    Returns
    -------
    bool
        True when a stale cache was dropped.
    """
    modules = tuple(modules)
    files = [f for f in (_origin(m) for m in modules) if f and os.path.isfile(f)]
    if not files:
        return False
    digest = hashlib.sha256()
    for f in files:
        with open(f, "rb") as fh:
            digest.update(fh.read())
    stamp = digest.hexdigest()
    group = hashlib.sha256("|".join(modules).encode()).hexdigest()[:12]
    cache = os.path.join(os.path.dirname(files[0]), "__pycache__")
    path = os.path.join(cache, f"numba-{group}.stamp")
    try:
        with open(path) as fh:
            if fh.read().strip() == stamp:
                return False
    except OSError:
        pass
    dropped = False
    try:
        for f in files:
            stem = os.path.splitext(os.path.basename(f))[0]
            folder = os.path.join(os.path.dirname(f), "__pycache__")
            for old in glob.glob(os.path.join(folder, f"{stem}.*.nb[ic]")):
                os.remove(old)
                dropped = True
        os.makedirs(cache, exist_ok=True)
        with open(path, "w") as fh:
            fh.write(stamp + "\n")
    except OSError:
        return False
    return dropped
