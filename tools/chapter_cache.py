"""Sphinx extension: a chapter is executed again exactly when what its outputs depend on changes,
and the chapters that need executing run two at a time.

The book is built with ``execute_notebooks: cache``: myst-nb looks each chapter up in
jupyter-cache (``_build/.jupyter_cache``), whose key is the chapter's code cells, and executes it
only on a miss. The code cells are not all a chapter's outputs depend on, so this extension adds
the rest to the key, as a last hidden cell (``remove-cell``) holding :func:`chapter_inputs`:

* the library: :func:`dualarm.teaching.store.library_digest` of the ``dualarm`` modules that the
  chapter's code cells import (with everything those import in turn);
* the environment: the Python version and the installed version of every package pinned in
  ``requirements.lock``;
* the switches: every ``DUALARM_*`` environment variable of the build (the quick Monte Carlo of
  the test suite, a plain-Python run), except :data:`NOT_INPUTS`;
* the vendored assets a chapter may embed (their pins in ``tools/vendor_assets.py``).

Sphinx itself re-reads only the pages whose source changed; ``env-get-outdated`` adds every
chapter whose inputs changed since its last reading. So a prose edit re-reads one page and
executes nothing, an edit of a chapter's code executes that chapter, and an edit of a library
module executes the chapters that import it.

When Sphinx starts reading the pages, the chapters that miss the cache start executing in
:data:`WORKERS` threads (each chapter in a kernel of its own, in its own folder), longest first
by the cache's record of their last execution (or, for a chapter never executed, by
:func:`expected_cost`). Sphinx reads the other pages meanwhile (the API reference's autodoc, the
pages without code), on the core the kernels leave, and the chapters last, in the order they
were started: as myst-nb comes to a chapter, it waits for its execution, whose executed
notebook is then put in the cache, where myst-nb finds it. When two or more chapters are to be
executed, the compiled kernels they need that the compile cache lacks are compiled first, once,
in one process for each compile group (:func:`precompile`): two chapter kernels starting cold
would each compile the same entry points side by side. A chapter whose execution fails is
left out of the cache, and myst-nb reports the failure as usual (a warning, which ``-W`` makes
an error, and the traceback in ``_build/html/reports/``), without executing it a second time.
The log says ``<chapter>: Executed notebook in <s> seconds`` for every chapter executed, as
myst-nb does, and ``<chapter>: No code cells, nothing to execute`` for a chapter without code
(it is cached as it is, without a kernel); the cache records when each was executed.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from importlib import metadata
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)

#: Chapters executed at once (the machine the book is built on has two cores).
WORKERS = 2
#: Environment variables that say where caches and browsers are, not what a chapter computes.
NOT_INPUTS = frozenset({"DUALARM_CACHE_DIR", "DUALARM_CHROMIUM"})
#: What the log says of a chapter without code cells.
NO_CODE = "No code cells"
#: The first line of the hidden cell that carries the inputs' digest.
MARK = "# dualarm chapter inputs:"

_CODE_FENCE = re.compile(r"^(`{3,})\{code-cell\}")
_IMPORT = re.compile(r"^\s*(?:from\s+(dualarm[\w.]*)\s+import\s+(.+)|import\s+(dualarm[\w.]*))")


def is_chapter(text: str) -> bool:
    """A MyST Markdown notebook: front matter with a kernelspec."""
    head = text[:2000]
    return head.startswith("---") and "kernelspec:" in head


def code_cells(text: str) -> list[str]:
    """The source of each ``{code-cell}`` of a MyST notebook, options included."""
    cells, lines, fence = [], [], None
    for line in text.splitlines():
        if fence is None:
            m = _CODE_FENCE.match(line)
            if m:
                fence, lines = m.group(1), []
        elif line.strip() == fence:
            cells.append("\n".join(lines))
            fence = None
        else:
            lines.append(line)
    return cells


def chapter_modules(text: str) -> set[str]:
    """The ``dualarm`` names the chapter's code cells import (``from dualarm.x import y`` gives
    ``dualarm.x`` and ``dualarm.x.y``: y may be a module)."""
    names = set()
    for cell in code_cells(text):
        joined = re.sub(r"\(\s*([^)]*)\)", lambda m: m.group(1).replace("\n", " "), cell)
        for line in joined.splitlines():
            m = _IMPORT.match(line)
            if not m:
                continue
            if m.group(3):
                names.add(m.group(3))
                continue
            names.add(m.group(1))
            for part in m.group(2).split(","):
                name = part.split(" as ")[0].strip()
                if name.isidentifier():
                    names.add(f"{m.group(1)}.{name}")
    return names


@functools.lru_cache(maxsize=8)
def installed_versions(lock: str) -> str:
    """``name=version`` of every package pinned in the lock's text ``lock``, as installed
    ("-" when it is not), one per line. Once per process and lock: it reads some two hundred
    packages' metadata, and a build asks for every chapter twice."""
    names = re.findall(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==", lock, re.M)
    lines = []
    for name in sorted(set(names)):
        try:
            version = metadata.version(name)
        except metadata.PackageNotFoundError:
            version = "-"
        lines.append(f"{name}={version}\n")
    return "".join(lines)


def environment_digest(root: Path) -> str:
    """The Python version, the installed version of every package pinned in the lock, the
    ``DUALARM_*`` switches of the environment and the vendored assets' pins."""
    h = hashlib.sha256(sys.version.encode())
    h.update(installed_versions((root / "requirements.lock").read_text()).encode())
    for key in sorted(os.environ):
        if key.startswith("DUALARM_") and key not in NOT_INPUTS:
            h.update(f"{key}={os.environ[key]}\n".encode())
    h.update((root / "tools" / "vendor_assets.py").read_bytes())
    return h.hexdigest()


def chapter_inputs(text: str, root: Path) -> str:
    """The digest of what a chapter's outputs depend on besides its code cells (see the module
    docstring); ``root`` is the repository (``src/dualarm`` and ``requirements.lock``)."""
    from dualarm.teaching.store import library_digest

    package = root / "src" / "dualarm"
    modules = chapter_modules(text)
    h = hashlib.sha256(environment_digest(root).encode())
    h.update(library_digest(sorted(modules) or ["dualarm"], package).encode())
    return h.hexdigest()[:32]


#: Calls that make a chapter long: batches of runs, Monte Carlo studies, explorer lattices.
HEAVY_CALLS = re.compile(
    r"\b(monte_carlo|controller_monte_carlo|simulate_batch|static_grid|static_explorer|"
    r"reaching_grid|reaching_time_grid|gain_explorer|compare_controllers|tune_hybrid)\("
)


def expected_cost(nb) -> int:
    """An order for chapters never executed before: the heavy calls of their code, then the
    number of simulations (the longest chapters start first, so that two workers finish
    together)."""
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    return 10 * len(HEAVY_CALLS.findall(code)) + code.count("simulate")


def precompile_command(missing) -> list[str]:
    """``python -m dualarm precompile --jobs N`` in the build's Python, one process for each
    compile group (:attr:`dualarm.__main__.Step.group`) among the ``missing`` steps. A group is
    compiled whole, by one process, and the groups are unequal (their
    :attr:`~dualarm.__main__.Step.weight`): split over two processes, one of them compiles two
    groups long after the other is done. In a process each, the groups share both cores until
    the end: from an empty compile cache on the book's 2-core machine, 66 s and 69 s, against
    76 s and 91 s with ``--jobs 2`` (measured in turn)."""
    jobs = len({step.group for step in missing})
    return [sys.executable, "-m", "dualarm", "precompile", "--jobs", str(jobs)]


def precompile() -> None:
    """:func:`precompile_command` for the entry points the chapters use whose compile group is
    not in the compile cache yet, each compiled once; nothing is started when the cache has
    them all. Its report goes to the log; a failure is logged and left to the chapters, which
    then compile what they need themselves."""
    from dualarm.__main__ import missing_steps

    missing = missing_steps()
    if not missing:
        return
    t0 = time.monotonic()
    done = subprocess.run(precompile_command(missing), capture_output=True, text=True)
    for line in (done.stdout + done.stderr).splitlines():
        if line.strip():
            logger.info(f"[chapter_cache] {line}")
    if done.returncode != 0:
        logger.info(f"[chapter_cache] precompile failed (status {done.returncode})")
    logger.info(f"[chapter_cache] precompile: {time.monotonic() - t0:.1f} s")


def with_inputs(text: str, digest: str) -> str:
    """The chapter with a last, hidden code cell that holds ``digest``."""
    return (
        text.rstrip("\n")
        + f"\n\n```{{code-cell}} ipython3\n:tags: [remove-cell]\n\n{MARK} {digest}\n```\n"
    )


# ------------------------------------------------------------------------------- the hooks


def _root(app) -> Path:
    return Path(app.confdir)


def _chapter_text(app, docname: str) -> str | None:
    path = Path(app.env.doc2path(docname))
    if path.suffix != ".md" or not path.is_file():
        return None
    text = path.read_text(encoding="utf-8")
    return text if is_chapter(text) and code_cells(text) else None


def _inputs(app) -> dict:
    env = app.env
    if not hasattr(env, "dualarm_chapter_inputs"):
        env.dualarm_chapter_inputs = {}
    return env.dualarm_chapter_inputs


def _on_config_inited(app, config) -> None:
    if config.nb_execution_mode == "cache" and not config.nb_execution_cache_path:
        config.nb_execution_cache_path = str(Path(app.outdir).parent / ".jupyter_cache")


def _on_source_read(app, docname: str, source: list) -> None:
    if app.config.nb_execution_mode != "cache":
        return
    text = source[0]
    if not (is_chapter(text) and code_cells(text)) or MARK in text:
        return
    digest = chapter_inputs(text, _root(app))
    _inputs(app)[docname] = digest
    source[0] = with_inputs(text, digest)


def _on_env_get_outdated(app, env, added, changed, removed) -> list[str]:
    """The chapters whose inputs changed since they were last read."""
    if app.config.nb_execution_mode != "cache":
        return []
    known = _inputs(app)
    stale = []
    for docname, digest in list(known.items()):
        if docname in added or docname in changed or docname in removed:
            continue
        text = _chapter_text(app, docname)
        if text is None:
            known.pop(docname)
        elif chapter_inputs(text, _root(app)) != digest:
            stale.append(docname)
    if stale:
        logger.info(f"[chapter_cache] inputs changed: {', '.join(sorted(stale))}")
    return stale


def _on_env_purge_doc(app, env, docname: str) -> None:
    _inputs(app).pop(docname, None)


def _on_env_before_read_docs(app, env, docnames: list[str]) -> None:
    """Execute the chapters about to be read that miss the cache, :data:`WORKERS` at a time."""
    if app.config.nb_execution_mode != "cache":
        return
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    from myst_nb.core.read import create_nb_reader

    cache = get_cache(app.config.nb_execution_cache_path)
    jobs = []
    for docname in docnames:
        path = Path(env.doc2path(docname))
        if path.suffix != ".md" or not is_chapter(path.read_text(encoding="utf-8")):
            continue
        arg = [path.read_text(encoding="utf-8")]
        app.events.emit("source-read", docname, arg)  # as Sphinx will read it
        nb = create_nb_reader(str(path), env.myst_config, env.mystnb_config, arg[0]).read(arg[0])
        try:
            cache.match_cache_notebook(nb)
            continue
        except KeyError:
            pass
        if not any(cell.cell_type == "code" for cell in nb.cells):
            # nothing to execute: the notebook is its own result, and needs no kernel
            cache.cache_notebook_bundle(
                CacheBundleIn(nb, str(path), data={"execution_seconds": 0.0}),
                check_validity=False,
                overwrite=True,
            )
            logger.info(f"{NO_CODE}, nothing to execute", location=docname)
            continue
        jobs.append((docname, path, nb))
    if not jobs:
        return
    last = {}
    for record in cache.list_cache_records():
        last[Path(record.uri).name] = (record.data or {}).get("execution_seconds", 0.0)
    jobs.sort(key=lambda job: (-last.get(job[1].name, 0.0), -expected_cost(job[2])))
    logger.info(
        f"[chapter_cache] executing {len(jobs)} chapters, {WORKERS} at a time: "
        + ", ".join(d for d, _, _ in jobs)
    )
    # Sphinx reads the other pages while the chapters execute, and the chapters last, in the
    # order they were started (about the order they finish in)
    executing = {d for d, _, _ in jobs}
    docnames[:] = [d for d in docnames if d not in executing] + [d for d, _, _ in jobs]
    _execute_in_background(jobs, env.mystnb_config, cache, compile_first=len(jobs) >= WORKERS)


def _execute_in_background(jobs, cfg, cache, compile_first: bool) -> None:
    """Start executing ``jobs`` (docname, path, notebook), :data:`WORKERS` at a time, once
    :func:`precompile` is done (with ``compile_first``), in threads of their own; each is
    waited for when myst-nb reads its chapter (:func:`_collect`)."""
    from jupyter_cache.executors.utils import single_nb_execution

    compiled = threading.Event()

    def compile_then_start():
        try:
            if compile_first:
                precompile()
        finally:
            compiled.set()

    def run(job):
        docname, path, nb = job
        compiled.wait()
        t0 = time.monotonic()
        result = single_nb_execution(
            nb,
            cwd=str(path.parent),
            timeout=cfg.execution_timeout,
            allow_errors=cfg.execution_allow_errors,
            meta_override=True,
        )
        return result, time.monotonic() - t0

    threading.Thread(target=compile_then_start, name="chapter-precompile", daemon=True).start()
    pool = ThreadPoolExecutor(WORKERS, thread_name_prefix="chapter")
    for job in jobs:
        _PENDING[str(job[1])] = (job, cache, pool.submit(run, job))
    pool.shutdown(wait=False)


def _collect(source: str) -> None:
    """Wait for the execution of the chapter at ``source``, if one was started, and put its
    executed notebook in the cache (or, when it failed, in :data:`_FAILED`), in the thread that
    reads the pages: the chapter's page is read right after."""
    from jupyter_cache.base import CacheBundleIn

    pending = _PENDING.pop(source, None)
    if pending is None:
        return
    (docname, path, nb), cache, future = pending
    result, seconds = future.result()
    if result.err is not None:
        # not cached; myst-nb reports it as it reads the page (_FailedClient)
        _FAILED[str(path)] = (nb, result)
        logger.info(f"[chapter_cache] {docname} failed after {seconds:.1f} s")
        return
    cache.cache_notebook_bundle(
        CacheBundleIn(nb, str(path), data={"execution_seconds": result.time}),
        check_validity=False,
        overwrite=True,
    )
    logger.info(f"Executed notebook in {result.time:.2f} seconds", location=docname)


def _on_build_finished(app, exception) -> None:
    """Drop the executions that no page read waited for (a build that stopped early)."""
    for _job, _cache, future in _PENDING.values():
        future.cancel()
    _PENDING.clear()


#: The chapters being executed, by path: (job, cache, future of (result, seconds)).
_PENDING: dict = {}
#: The chapters whose execution failed in this build: {path: (notebook, execution result)}.
_FAILED: dict = {}


def _failed_client_factory():
    """A myst-nb client for a chapter whose execution failed here: the notebook as far as it
    ran, and the failure, which myst-nb then reports as its own (a warning, and the traceback in
    ``reports/``) without executing the chapter a second time."""
    from myst_nb.core.execute.base import NotebookClientBase

    class FailedClient(NotebookClientBase):
        def start_client(self):
            nb, result = self._kwargs["failed"]
            self._notebook = nb
            name = result.err.__class__.__name__
            self.logger.warning(f"Executing notebook failed: {name}", subtype="exec")
            self.exec_metadata = {
                "mtime": time.time(),
                "runtime": result.time,
                "method": "cache",
                "succeeded": False,
                "error": name,
                "traceback": result.exc_string,
            }

    return FailedClient


def _report_failures_through_myst_nb() -> None:
    import myst_nb.sphinx_ as parser

    if getattr(parser.create_client, "_dualarm", False):
        return
    original = parser.create_client
    failed_client = _failed_client_factory()

    def create_client(notebook, source, nb_config, logger, read_fmt=None):
        _collect(str(source))
        failed = _FAILED.pop(str(source), None)
        if failed is not None:
            return failed_client(notebook, Path(source), nb_config, logger, failed=failed)
        return original(notebook, source, nb_config, logger, read_fmt)

    create_client._dualarm = True
    parser.create_client = create_client


def setup(app):
    _report_failures_through_myst_nb()
    app.connect("config-inited", _on_config_inited)
    app.connect("source-read", _on_source_read)
    app.connect("env-get-outdated", _on_env_get_outdated)
    app.connect("env-purge-doc", _on_env_purge_doc)
    app.connect("env-before-read-docs", _on_env_before_read_docs)
    app.connect("build-finished", _on_build_finished)
    return {"parallel_read_safe": False, "parallel_write_safe": True, "env_version": 1}
