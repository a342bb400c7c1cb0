"""The equation map names only functions and tests that exist, and covers (1)-(38)."""

import re
from pathlib import Path

import pytest

from dualarm.teaching.eqmap import EQUATIONS, as_markdown, resolve

TESTS = Path(__file__).parent


def test_covers_every_equation_once():
    assert [e.number for e in EQUATIONS] == [str(n) for n in range(1, 39)]


@pytest.mark.parametrize("entry", EQUATIONS, ids=lambda e: f"eq{e.number}")
def test_functions_and_tests_exist(entry):
    assert entry.functions and entry.tests
    for f in entry.functions:
        assert callable(resolve(f)), f
    for t in entry.tests:
        file, _, name = t.partition("::")
        text = (TESTS / file).read_text(encoding="utf-8")
        assert re.search(rf"^def {re.escape(name)}\(", text, re.M), t


def test_markdown_has_a_row_per_equation():
    assert as_markdown().count("\n| (") == 38


def test_function_links_point_at_api_entries():
    from dualarm.teaching.apiref import api_markdown

    labels = set(re.findall(r"^\((api-[^)]*)\)=", api_markdown(), re.M))
    used = set(re.findall(r"<(api-[^>]*)>", as_markdown()))
    assert len(used) >= 38 and used <= labels, sorted(used - labels)
