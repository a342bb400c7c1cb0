"""The browser kernels in a Web Worker of the page: one ``<script>`` that any explorer includes.

:func:`worker_script_html` is a ``<script>`` element that defines ``window.dualarmKernels``.
It holds the ES modules of :mod:`dualarm.views.browser_kernel` (``js/*.mjs``) turned into one
classic worker script (:func:`worker_source`: the modules as
:func:`dualarm.views.browser_page.inline_modules` writes them, into ``self.dualarmModules``),
which it starts from a Blob URL. So the worker needs no file beside the page: it runs from
``file://`` as over http, offline. At page load the worker runs each kernel once on a short
input (its JavaScript engine compiles it then, not on the reader's first release). A second
copy of the script on the same page does nothing (a global guard).

In the page::

    const vsc = window.dualarmKernels.client("vsc");
    vsc.run(input).then((result) => { if (result !== null) draw(result); });

``client(kind)`` is a client of the kernel ``kind`` of :data:`WORKER_KERNELS`; its
``run(input)`` returns a promise of what the kernel's function returns (``simulate`` of
``kernel.mjs``: ``{out, rows, status, width}``, ``out`` a Float64Array), plus ``ms``, the
run's time in the worker. One run per client is in flight: a newer ``run`` supersedes the older
ones, whose promises resolve ``null`` (a run the worker has started finishes, and its answer is
dropped; one that waits behind it is never posted). A kernel that throws rejects the promise
with its message. ``window.dualarmKernels.ready`` resolves when the warm-up runs are done.

Adding a kernel is one entry of :data:`WORKER_KERNELS`: its modules in dependency order, the
function that runs it, and a short input for the warm-up.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

from dualarm.views.browser_kernel import (
    KERNEL_MODULE,
    MODEL_MODULE,
    SLIDING1D_MODULE,
    WALL_MODEL_MODULE,
    WALL_MODULE,
    kernel_input,
    sliding1d_input,
    wall_input,
)
from dualarm.views.browser_page import inline_modules

__all__ = ["WorkerKernel", "WORKER_KERNELS", "worker_source", "worker_script_html"]


class WorkerKernel(NamedTuple):
    """One kernel of the worker.

    Attributes
    ----------
    modules : tuple of Path
        Its ES modules, each after the ones it imports (a module already listed for another
        kernel is included once).
    function : str
        The exported function of the last module that runs it: ``function(input) -> result``.
    warm_input : callable
        ``warm_input() -> dict``: a short input, run once when the page loads.
    """

    modules: tuple[Path, ...]
    function: str
    warm_input: Callable[[], dict]


def _vsc_warm() -> dict:
    from dualarm.sim.scenario import paper_scenario

    return kernel_input(paper_scenario(), 0.05)


def _sliding1d_warm() -> dict:
    from dualarm.sliding1d import free_motion_case

    return sliding1d_input(free_motion_case(), 0.05)


def _wall_warm() -> dict:
    from dualarm.wall.cases import chapter_case

    return wall_input(chapter_case(), 0.2)  # 100 samples: the engine optimises the loop


#: The kernels of the worker, by kind (the argument of ``dualarmKernels.client``).
WORKER_KERNELS: dict[str, WorkerKernel] = {
    "vsc": WorkerKernel((MODEL_MODULE, KERNEL_MODULE), "simulate", _vsc_warm),
    "sliding1d": WorkerKernel((SLIDING1D_MODULE,), "simulate1d", _sliding1d_warm),
    "wall": WorkerKernel((WALL_MODEL_MODULE, WALL_MODULE), "simulateWall", _wall_warm),
}

#: The worker's message loop: a message {kind, input, id} gets {id, result, ms} or {id, error}.
_WORKER_LOOP = """
const __kernels = %s;
self.onmessage = (event) => {
  const { kind, input, id } = event.data;
  try {
    const run = __kernels[kind];
    if (!run) throw new Error("no browser kernel " + JSON.stringify(kind));
    const t0 = performance.now();
    const result = run(input);
    const ms = performance.now() - t0;
    const moved = result && result.out && result.out.buffer ? [result.out.buffer] : [];
    self.postMessage({ id, result, ms }, moved);
  } catch (err) {
    self.postMessage({ id, error: String((err && err.message) || err) });
  }
};
"""


def worker_source(kernels: dict[str, WorkerKernel] | None = None) -> str:
    """The worker's classic script: the modules of ``kernels`` (default
    :data:`WORKER_KERNELS`), each once, in order, then its message loop.

    Raises
    ------
    ValueError
        A module imports one that is not listed before it, or holds an ``import`` or
        ``export`` form that cannot be inlined (e.g. ``export default``).
    """
    kernels = WORKER_KERNELS if kernels is None else kernels
    paths = list(dict.fromkeys(path for kernel in kernels.values() for path in kernel.modules))
    parts = [inline_modules(paths, into="self.dualarmModules")]
    table = ", ".join(
        f"{json.dumps(kind)}: self.dualarmModules[{json.dumps(k.modules[-1].name)}].{k.function}"
        for kind, k in kernels.items()
    )
    parts.append(_WORKER_LOOP % ("{" + table + "}"))
    return "\n".join(parts)


#: The page's side: window.dualarmKernels, its clients and the warm-up (see the module's text).
_PAGE = """(function () {
"use strict";
if (window.dualarmKernels) return;
const SOURCE = %s;
const WARM = %s;
const url = URL.createObjectURL(new Blob([SOURCE], { type: "text/javascript" }));
const worker = new Worker(url);
const waiting = new Map();
let nextId = 1;
worker.onmessage = (event) => {
  const back = waiting.get(event.data.id);
  if (!back) return;
  waiting.delete(event.data.id);
  back(event.data);
};
worker.onerror = (event) => console.error("dualarm browser kernel:", event.message);
function post(kind, input) {
  const id = nextId++;
  return new Promise((resolve) => {
    waiting.set(id, resolve);
    worker.postMessage({ kind, input, id });
  });
}
function client(kind) {
  let current = null; // the job in flight
  let queued = null; // the newest job waiting for it
  const drop = (job) => {
    if (job && !job.dropped) {
      job.dropped = true;
      job.resolve(null);
    }
  };
  function start(job) {
    current = job;
    post(kind, job.input).then((answer) => {
      current = null;
      if (!job.dropped) {
        if (answer.error !== undefined) {
          job.reject(new Error(answer.error));
        } else {
          const result = answer.result;
          if (result && typeof result === "object") result.ms = answer.ms;
          job.resolve(result);
        }
      }
      const next = queued;
      queued = null;
      if (next) start(next);
    });
  }
  return {
    kind,
    run(input) {
      return new Promise((resolve, reject) => {
        const job = { input, resolve, reject, dropped: false };
        drop(current);
        drop(queued);
        if (current) queued = job;
        else start(job);
      });
    },
  };
}
const ready = Promise.all(Object.keys(WARM).map((kind) => post(kind, WARM[kind])));
window.dualarmKernels = { client, ready, kinds: Object.keys(WARM) };
})();"""


def worker_script_html(kernels: dict[str, WorkerKernel] | None = None) -> str:
    """The ``<script>`` element that defines ``window.dualarmKernels`` (see the module's text),
    with the kernels ``kernels`` (default :data:`WORKER_KERNELS`) in its worker; safe to
    include once per explorer (a second copy on a page does nothing)."""
    kernels = WORKER_KERNELS if kernels is None else kernels
    warm = {kind: k.warm_input() for kind, k in kernels.items()}
    script = _PAGE % (
        json.dumps(worker_source(kernels)),
        json.dumps(warm, separators=(",", ":"), allow_nan=False),
    )
    return '<script class="dualarm-kernels">' + script.replace("</", "<\\/") + "</script>"
