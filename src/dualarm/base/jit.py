"""The one switch between the readable model and its compiled fast path.

Every model kernel is decorated with :func:`kernel`. With numba installed the very same function
is compiled (``numba.njit``, cached on disk); the plain Python function stays reachable as
``f.py_func``. Set ``DUALARM_NO_JIT=1`` to run everything as plain Python (slow, for debugging).
There is no second hand-written copy of the model.
"""

from __future__ import annotations

import hashlib
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

F = TypeVar("F", bound=Callable)

try:  # pragma: no cover - exercised through the environment
    import numba as _numba
except ImportError:  # pragma: no cover
    _numba = None

JIT_ENABLED: bool = _numba is not None and os.environ.get("DUALARM_NO_JIT", "0") != "1"


#: The floors the compiled loop is built from: every module in them is hashed, kernel or not,
#: since the kernels also take their named tuples (the controller interface, the loop's records)
#: and their named indices (geom, dist, the output row) from them.
COMPILED_FLOORS = ("base", "model", "control", "sim")


def source_digest(package: Path | None = None) -> str:
    """A digest of every module the compiled code is built from (and of the numba and Python
    versions): every module of :data:`COMPILED_FLOORS`, and every other module of the package
    that holds a kernel.

    numba's own cache is keyed on each function's file only: a cached caller would keep an old
    copy of a callee edited in another module, or of a named tuple or an index constant it
    imports. Keying the cache folder on all these modules together makes any edit of one
    recompile everything, once.

    Parameters
    ----------
    package : Path, optional
        The package folder (default: this package's).
    """
    root = Path(__file__).parents[1] if package is None else Path(package)
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        text = path.read_bytes()
        kernels = b"@kernel" in text or b"@parallel_kernel" in text
        if rel.split("/")[0] not in COMPILED_FLOORS and not kernels:
            continue
        h.update(rel.encode())
        h.update(text)
    h.update(f"{getattr(_numba, '__version__', '')} {sys.version}".encode())
    return h.hexdigest()[:16]


#: Where compiled kernels are cached (``DUALARM_CACHE_DIR`` overrides the parent folder); set
#: when the package is imported, to a folder of this machine.
#:
#: :meta hide-value:
CACHE_DIR: Path | None = None
if JIT_ENABLED:
    _root = Path(os.environ.get("DUALARM_CACHE_DIR", Path.home() / ".cache" / "dualarm"))
    CACHE_DIR = _root / f"numba-{source_digest()}"
    _numba.config.CACHE_DIR = str(CACHE_DIR)

#: The package folder; :class:`PackageCacheLocator` names its modules' cache folders from it.
PACKAGE_ROOT = Path(__file__).resolve().parents[1]


def package_cache_subpath(py_file: str | Path) -> str | None:
    """The cache folder (inside :data:`CACHE_DIR`) of the kernels defined in ``py_file``, named
    by the module's folder inside the package (``"dualarm-model-generated"``); None for a file
    outside the package."""
    folder = Path(os.path.realpath(py_file)).parent
    try:
        inside = folder.relative_to(PACKAGE_ROOT)
    except ValueError:
        return None
    return "-".join((PACKAGE_ROOT.name, *inside.parts))


if JIT_ENABLED:  # pragma: no branch
    from numba.core import caching as _caching

    #: True when copies of the package share one compile cache (:class:`PackageCacheLocator`):
    #: recent numba keys its cache index on each source file's content; older versions key it
    #: on the file's time stamp, which differs between copies, and keep numba's own locator.
    SHARED_CACHE = hasattr(_caching, "_hash_source_file")
else:  # pragma: no cover
    SHARED_CACHE = False

if SHARED_CACHE:

    class PackageCacheLocator(_caching.UserProvidedCacheLocator):
        """numba's cache locator for the package's kernels: one cache per content, not per copy.

        numba's own locator names a module's cache folder after the module's absolute path, so
        that each clone or worktree of the repository would compile every kernel again, though
        :data:`CACHE_DIR` is keyed on the sources (:func:`source_digest`) and numba's index on
        each file's content. Named by the module's place inside the package, the folder is the
        same for every copy of the same sources (a fresh clone, a worktree, a copy that a test
        makes): each loads the kernels that any of them compiled.
        """

        def __init__(self, py_func, py_file):
            super().__init__(py_func, py_file)
            self._cache_path = os.path.join(_numba.config.CACHE_DIR, package_cache_subpath(py_file))

        @classmethod
        def from_function(cls, py_func, py_file):
            if package_cache_subpath(py_file) is None:
                return None  # not ours: numba's own locators take it
            return super().from_function(py_func, py_file)

    if PackageCacheLocator not in _caching.CacheImpl._locator_classes:
        _caching.CacheImpl._locator_classes.insert(0, PackageCacheLocator)


def kernel(fn: F | None = None, *, inline: bool = True, nogil: bool = False):
    """Compile ``fn`` with ``numba.njit(cache=True)`` when the JIT is enabled, else return it.

    ``@kernel`` functions are inlined into their compiled callers at numba's IR level
    (``inline="always"``): a small function that allocates its result then costs no call and no
    reference counting of its array arguments, which in numba cost more than the arithmetic of a
    3 x 3 product. The few large kernels that several others call (the plant state, the
    controller, the loop itself) are ``@kernel(inline=False)``: inlining those too would multiply
    the compile time and memory several times over. Called from Python, both kinds are ordinary
    compiled functions. ``nogil=True`` releases the GIL while the compiled function runs (the
    loop's slice: a batch runs its runs in threads).
    """

    def wrap(f: F) -> F:
        if not JIT_ENABLED:
            return f
        opts = {"cache": True, "inline": "always"} if inline else {"cache": True}
        if nogil:
            opts["nogil"] = True
        return _numba.njit(**opts)(f)  # type: ignore[return-value]

    return wrap if fn is None else wrap(fn)


def parallel_kernel(fn: F) -> F:
    """Like :func:`kernel`, with ``parallel=True``: loops written ``for b in prange(n)`` run on
    all cores (numba's threading layer). Only the batch drivers use it; without the JIT it is
    the plain function and :data:`prange` is ``range``."""
    if not JIT_ENABLED:
        return fn
    return _numba.njit(cache=True, parallel=True)(fn)  # type: ignore[return-value]


#: ``numba.prange`` under the JIT, ``range`` without it.
prange = _numba.prange if JIT_ENABLED else range


def run_of(batch, b: int):
    """Run ``b`` of a batch record: a record of the same named-tuple type whose every field is
    field[b] of ``batch`` (a copy for array fields, the scalar for 1-D fields).

    The batch drivers use it to hand each run its own inputs; it is driven by the record's
    fields, so a field added to a record needs no change here. Under the JIT it is compiled for
    each record type (:func:`numba.extending.overload`).
    """
    return type(batch)(*(a[b].copy() if a.ndim > 1 else a[b] for a in batch))


def kernel_switch(functions: tuple, args: tuple[str, ...]) -> Callable:
    """``switch(code, *args)``: the call ``functions[code](*args)``, compiled as a chain of
    branches on ``code``.

    A table of kernels that share a signature (the controllers of
    :mod:`dualarm.control.controllers`) becomes one call that compiled code can make: numba
    takes no list of functions indexed at run time, so under the JIT the branches are
    generated from the table (:func:`numba.extending.overload`: one ``if code == i`` per
    distinct function, the last one the default, and entries that repeat a function share its
    branch). The generated code is compiled into its callers, so numba's disk cache keeps
    working; the table must sit in a module that :func:`source_digest` hashes (one with a
    ``@kernel``), so that an edit of the table recompiles them.

    Parameters
    ----------
    functions : tuple of kernels
        ``functions[code]`` serves ``code``. Codes outside ``range(len(functions))`` must be
        refused before they reach the switch (compiled, they run the last function).
    args : tuple of str
        The names of the arguments the functions take, in order.
    """
    functions = tuple(functions)
    if not functions or not all(callable(f) for f in functions):
        raise ValueError(f"functions must be a non-empty tuple of kernels, got {functions!r}")
    if not all(isinstance(a, str) and a.isidentifier() for a in args):
        raise ValueError(f"args must be argument names, got {args!r}")
    names = ", ".join(args)
    # one branch per distinct function, in order of first use; the last is the default
    groups: dict[int, list[int]] = {}
    for code, f in enumerate(functions):
        groups.setdefault(id(f), []).append(code)
    namespace = {"functions": functions}
    lines = [f"def impl(code, {names}):"]
    for i, codes in enumerate(groups.values()):
        namespace[f"f{i}"] = functions[codes[0]]
        if i == len(groups) - 1:
            lines.append(f"    return f{i}({names})")
        else:
            lines.append(f"    if {' or '.join(f'code == {c}' for c in codes)}:")
            lines.append(f"        return f{i}({names})")
    source = (
        f"def switch(code, {names}):\n    return functions[code]({names})\n\n\n"
        f"def typer(code, {names}):\n    return impl\n\n\n" + "\n".join(lines) + "\n"
    )
    exec(source, namespace)  # the table drives the source: one line per function
    switch = namespace["switch"]
    switch.__doc__ = f"``functions[code]({names})`` over the {len(functions)} functions of a table."
    if JIT_ENABLED:
        _overload(switch, inline="always")(namespace["typer"])
    return switch


if JIT_ENABLED:  # pragma: no branch
    from numba import types as _types
    from numba.extending import overload as _overload

    @_overload(run_of, inline="always")
    def _run_of_compiled(batch, b):
        """The compiled :func:`run_of`, generated for the record type at hand."""
        parts = [
            f"batch[{i}][b].copy()"
            if isinstance(t, _types.Array) and t.ndim > 1
            else f"batch[{i}][b]"
            for i, t in enumerate(batch.types)
        ]
        source = f"def impl(batch, b):\n    return record({', '.join(parts)})\n"
        namespace = {"record": batch.instance_class}
        exec(source, namespace)  # one line per field, so the record type's fields drive it
        return namespace["impl"]
