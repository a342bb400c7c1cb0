"""tools/chapter_cache.py without a build: the compile step before the chapters execute
(tests/book/test_rebuild.py builds copies of the book to test what the cache executes)."""

from __future__ import annotations

import sys

from dualarm.__main__ import precompile_parts, precompile_steps
from tests import load_tool

chapter_cache = load_tool("chapter_cache")


def _jobs(cmd: list[str]) -> int:
    assert cmd[:4] == [sys.executable, "-m", "dualarm", "precompile"], cmd
    assert cmd[4] == "--jobs", cmd
    return int(cmd[5])


def test_precompile_starts_one_process_per_missing_group_each_with_work():
    """The processes that ``precompile --jobs N`` starts (its parts) compile one whole group
    each, and every group missing from the compile cache has its own."""
    steps = precompile_steps()
    for missing in (steps, [s for s in steps if s.group == steps[-1].group]):
        jobs = _jobs(chapter_cache.precompile_command(missing))
        parts = precompile_parts(missing, jobs)
        groups = [{s.group for s in part} for part in parts]
        assert all(len(g) == 1 for g in groups), groups
        assert set().union(*groups) == {s.group for s in missing}
    assert _jobs(chapter_cache.precompile_command(steps)) >= 3  # the loop, the model, the wall
