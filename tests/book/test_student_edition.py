"""The student edition (``DUALARM_EDITION=student``) has every exercise and no solution.

The student edition (``student_html`` in tests/book/conftest.py) is built without executing the
chapters (``execute_notebooks: off`` through a copy of ``_config.yml``): the solutions are
Markdown, so what the edition leaves out does not depend on execution, and the build takes well
under a minute instead of the full build's minutes. The normal edition is the session's own book
build (``built_html``): it must have every solution, collapsed, so that the student check cannot
pass on a build that lost its solutions for another reason.

The student build leaves out the API reference (``book/api/``, and viewcode's source pages),
which is about half of its work. Every other page of the book is built and checked, and an API
page cannot show a solution: a solution reaches a page only through a ``{solution}`` directive
or a code cell tagged ``solution`` (``tools/student_edition.py`` removes both, from every page
alike), and :func:`test_the_api_reference_has_no_solution_to_hide` checks that the API pages'
sources and the docstrings they are generated from hold neither.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests import ROOT
from tests.chromium import serve

pytestmark = [pytest.mark.book, pytest.mark.timeout(1200)]

_EXERCISE_LABEL = re.compile(r"^:label: (ex-[\w-]+)", re.M)
#: A solution in MyST (``{solution}``), in reStructuredText (``.. solution::``), or a cell's tag.
_ANY_SOLUTION = re.compile(r"\{solution\}|\.\.\s+solution::|tags:.*\bsolution\b")
_SOLUTION = re.compile(r"^````\{solution\} (ex-[\w-]+)", re.M)


def _chapter_labels(pattern: re.Pattern) -> dict[str, list[str]]:
    """{chapter stem: [labels]} of the exercises or solutions in book/*.md."""
    found = {}
    for md in sorted((ROOT / "book").glob("*.md")):
        labels = pattern.findall(md.read_text(encoding="utf-8"))
        if labels:
            found[md.stem] = labels
    return found


def _page(html: Path, stem: str) -> str:
    return (html / "book" / f"{stem}.html").read_text(errors="replace")


def test_every_exercise_has_a_solution():
    """Each {exercise} of the chapters has its {solution}, with the dropdown class."""
    exercises, solutions = _chapter_labels(_EXERCISE_LABEL), _chapter_labels(_SOLUTION)
    assert sum(map(len, exercises.values())) >= 20
    assert exercises == solutions
    for md in sorted((ROOT / "book").glob("*.md")):
        text = md.read_text(encoding="utf-8")
        for block in re.findall(r"````\{solution\}[^\n]*\n([^\n]*)", text):
            assert block == ":class: dropdown", f"{md.name}: a solution that is not collapsible"


def test_the_api_reference_has_no_solution_to_hide():
    """The API pages, left out of the student build, are made from these sources only."""
    sources = sorted((ROOT / "book" / "api").glob("*.md"))
    sources += sorted((ROOT / "src" / "dualarm").rglob("*.py"))
    assert len(sources) > 20
    found = [p for p in sources if _ANY_SOLUTION.search(p.read_text(encoding="utf-8"))]
    assert found == []
    # the pattern finds what it must in the chapters
    assert all(
        _ANY_SOLUTION.search((ROOT / "book" / f"{stem}.md").read_text())
        for stem in _chapter_labels(_SOLUTION)
    )


def test_normal_edition_has_the_solutions(built_html):
    for stem, labels in _chapter_labels(_SOLUTION).items():
        page = _page(built_html, stem)
        assert page.count('class="solution') == len(labels), stem
        assert page.count("dropdown") >= len(labels), stem
        for label in labels:
            assert f'id="{label}"' in page, f"{stem}: exercise {label} is not in the page"
        assert "tag_solution" in page, f"{stem}: the worked answers' check cell is missing"


def test_student_edition_has_no_solution(student_html):
    for stem, labels in _chapter_labels(_EXERCISE_LABEL).items():
        page = _page(student_html, stem)
        for label in labels:
            assert f'id="{label}"' in page, f"{stem}: exercise {label} is missing"
        assert 'class="solution' not in page, f"{stem}: a solution block"
        assert "Solution to" not in page, f"{stem}: a solution title"
        assert "tag_solution" not in page, f"{stem}: a cell that checks the worked answers"
    # and no page anywhere in the student edition carries a solution
    for page in student_html.rglob("*.html"):
        assert 'class="solution' not in page.read_text(errors="replace"), page


@pytest.mark.browser
def test_solution_dropdown_opens_on_click(built_html, book_url, offline_page):
    stem, labels = next(iter(_chapter_labels(_SOLUTION).items()))
    with offline_page(f"{book_url}book/{stem}.html") as page:
        # sphinx-togglebutton turns the "dropdown" admonition into a collapsed toggle
        solution = page.locator("div.solution.dropdown").first
        body = solution.locator("section").first
        page.wait_for_selector("div.solution.toggle-hidden")
        assert not body.is_visible()
        solution.locator(".admonition-title").click()
        body.wait_for(state="visible")
        assert "toggle-hidden" not in solution.get_attribute("class")
        assert page.outside == []


@pytest.mark.browser
def test_student_edition_shows_exercises_only(student_html, offline_page):
    stem, labels = next(iter(_chapter_labels(_EXERCISE_LABEL).items()))
    with serve(student_html) as url, offline_page(f"{url}book/{stem}.html") as page:
        assert page.locator(f"#{labels[0]}").is_visible()
        assert page.locator(".solution").count() == 0
        assert page.get_by_text("Solution to").count() == 0
