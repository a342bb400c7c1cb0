"""Work around a lost wake-up when nbclient waits for a kernel message.

nbclient waits for a cell's ``execute_reply`` with one ``get_msg(timeout=<cell timeout>)`` on
the shell channel (and for outputs with ``get_msg(timeout=None)`` on IOPub). Now and then the
asyncio poll of the ZeroMQ socket is not woken when the message arrives (a ZeroMQ descriptor is
edge-triggered); the poll only returns at its timeout, and then finds the message as if nothing
had happened. Observed here on the ``ipywidgets.interact`` cell of chapter 1: about one run in
six, the cell "took" exactly its timeout (600 s in the book build) with an idle kernel and no
error. Reported upstream as jupyter/nbclient#312 (open).

:func:`apply` makes every asynchronous channel wait in slices of at most one second; each
slice ends with a non-blocking poll, so a missed wake-up costs at most a second. Timeouts keep
their meaning. It is applied by the root ``conftest.py`` (chapters run as tests) and, as a
Sphinx extension listed in ``_config.yml``, in the book build.
"""

from __future__ import annotations

import time
from queue import Empty

SLICE = 1.0  # seconds


def apply() -> None:
    """Patch ``jupyter_client``'s asynchronous channel ``get_msg`` (idempotent)."""
    from jupyter_client.channels import AsyncZMQSocketChannel

    if getattr(AsyncZMQSocketChannel.get_msg, "_dualarm_sliced", False):
        return
    original = AsyncZMQSocketChannel.get_msg

    async def get_msg(self, timeout: float | None = None):
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = SLICE if deadline is None else max(0.0, deadline - time.monotonic())
            try:
                return await original(self, timeout=min(SLICE, left))
            except Empty:
                if deadline is not None and time.monotonic() >= deadline:
                    raise

    get_msg._dualarm_sliced = True  # type: ignore[attr-defined]
    get_msg.__doc__ = original.__doc__
    AsyncZMQSocketChannel.get_msg = get_msg  # type: ignore[method-assign]


def setup(app):
    apply()
    return {"parallel_read_safe": True, "parallel_write_safe": True}
