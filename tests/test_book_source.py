"""The chapters' Markdown source: inline math never broken by a line that Markdown reads as a
list item (a line starting with "- " or "+ " inside an open $...$ becomes a bullet, and the
page shows raw TeX)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
FENCE = re.compile(r"^(`{3,}|:{3,})")
BULLET = re.compile(r"^[-+*] ")


def broken_inline_math(text: str) -> list[int]:
    """Line numbers (1-based) that start a list item while an inline $...$ is still open."""
    bad, in_fence, open_dollar = [], False, False
    for n, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line.strip()):
            in_fence, open_dollar = not in_fence, False
            continue
        if in_fence or line.strip().startswith("$$"):
            open_dollar = False
            continue
        if not line.strip():
            open_dollar = False
            continue
        if open_dollar and BULLET.match(line):
            bad.append(n)
        dollars = len(re.findall(r"(?<!\\)\$", line.replace("$$", "")))
        open_dollar ^= dollars % 2 == 1
    return bad


def test_the_check_sees_a_broken_formula():
    assert broken_inline_math("text $a - b\n- c$ more\n") == [2]
    assert broken_inline_math("text $a - b$\n- a real bullet\n") == []


@pytest.mark.parametrize("chapter", sorted(BOOK.glob("*.md")), ids=lambda p: p.name)
def test_no_inline_formula_is_split_by_a_list_marker(chapter):
    assert broken_inline_math(chapter.read_text(encoding="utf-8")) == []
