"""No observed result is stated as proven, in the chapters' sources or in the built book.

The phrases checked (case-insensitive): "guarantee", "guarantees", "guaranteed",
"guaranteeing", "proven", "proves", "provably", "the proof", "Theorem 1", "certain",
"certainly" (:data:`CLAIM`).

The rule works sentence by sentence. A sentence *speaks of an observed result* when it names a
run, a simulation, a Monte Carlo, draws, a measurement, the sampled loop or a panel
(:data:`OBSERVED`), or when it is the comment of an ``assert`` in a code cell (which checks
what the cell has just computed). In such a sentence every claim phrase must have a qualifier within
:data:`WINDOW` words of it that limits it (:data:`QUALIFIER`: a negation such as "not",
"no", "nothing", "cannot", "neither", or one of "only", "if", "unless", "without", "observed",
"evidence", "certificate", "after the fact", "ideal", "continuous", "family"): "observed, not
proven", "no theorem covers", "Theorem 1 covers the ideal law" pass; "the Monte Carlo proves
the box precision" does not. Sentences that pass the rule only by an explicit decision are
listed in :data:`ALLOWED`, each with its reason.

The sources are the Markdown of every chapter (prose, directives, proofs, exercises) and, in
the code cells, the comments and string literals (what a cell prints); the built book adds the
outputs of the cells and the status lines of the panels (the text of every page).
"""

from __future__ import annotations

import html as html_lib
import io
import re
import tokenize

import pytest

from tests.book.chapters import BOOK, notebook

CLAIM = re.compile(
    r"\b(guarantee[sd]?|guaranteeing|proven|proves|provably|the proof|theorem 1|certain(?:ly)?)\b",
    re.I,
)
OBSERVED = re.compile(
    r"\b(runs?|simulat\w*|monte carlo|draws?|measured|in the loop|sampled|panels?|this plant)\b",
    re.I,
)
QUALIFIER = re.compile(
    r"\b(not|no|nothing|cannot|never|neither|nor|without|only|unless|if|observed|evidence|"
    r"certificate|after the fact|ideal|continuous|continuous-time|family)\b",
    re.I,
)
#: A code line that asserts a computed result.
ASSERT = re.compile(r"\s*assert\b")
#: Words on either side of a claim phrase in which a qualifier must stand.
WINDOW = 8
#: Sentences (a distinctive fragment of each) that pass by decision, and why.
ALLOWED = {
    "Theorem 1 rests on the assumptions A1-A6": "'measured states' names the sensors of "
    "assumption A4, not an observed result",
    "How the proof of Theorem 1 turns the control law into a bound": "announces the chapter: "
    "the comparison with the simulation is a question it asks, not a claim",
    "W (<= 0 as proven)": "the tools chapter checks on random draws an inequality it has proven "
    "for every state; the draws test the derivation, they are not its evidence",
    'what the "guaranteed precision" of the paper': "quotes the paper's phrase in order to "
    "examine it; the same sentence says that nothing proves the box",
}

PAGES = sorted(
    p for p in BOOK.glob("*.md") if p.stem[0].isdigit() or p.stem in ("intro", "references")
)


def sentences(text: str) -> list[str]:
    """``text`` cut into sentences: paragraphs, headings and list items first, then at a full
    stop before a capital; math replaced by X, cross-references by REF."""
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.S)
    text = re.sub(r"\$[^$\n]*\$", "X", text)
    text = re.sub(r"\{[a-z:-]+\}`[^`]*`", "REF", text)
    out = []
    for para in re.split(r"\n\s*\n|\n(?=#)|\n(?=[-*] )|\n(?=\d+\. )", text):
        para = re.sub(r"\s+", " ", para).strip()
        out += [s for s in re.split(r"(?<=[.!?;])\s+(?=[A-Z(*`\"])", para) if s]
    return out


def unqualified_claims(sentence: str, observed: bool = False) -> list[str]:
    """The claim phrases of ``sentence`` with no qualifier near them, if it speaks of an
    observed result or ``observed`` says that it stands beside one (empty otherwise)."""
    if any(a in sentence for a in ALLOWED):
        return []
    if not (observed or OBSERVED.search(sentence)):
        return []
    words = sentence.split()
    bad = []
    for m in CLAIM.finditer(sentence):
        i = len(sentence[: m.start()].split())
        near = " ".join(words[max(0, i - WINDOW) : i + WINDOW + 3])
        if not QUALIFIER.search(near):
            bad.append(m.group(0))
    return bad


def cell_texts(code: str) -> list[tuple[str, bool]]:
    """The comments and string literals of a code cell, each with whether it stands beside an
    observed result: a comment on an ``assert`` line (an assertion checks what the cell has just
    computed, so ``assert mc.n_failed == 0  # Theorem 1`` states an observation as a theorem)."""
    code = "\n".join(ln for ln in code.splitlines() if ln.lstrip()[:1] not in "%!")
    lines = code.splitlines()
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(code).readline))
    except (tokenize.TokenError, IndentationError):
        return [(code, False)]
    return [
        (tok.string, tok.type == tokenize.COMMENT and bool(ASSERT.match(lines[tok.start[0] - 1])))
        for tok in tokens
        if tok.type in (tokenize.COMMENT, tokenize.STRING)
    ]


def source_texts(path) -> list[tuple[str, bool]]:
    """The Markdown cells of a chapter, and the comments and strings of its code cells, each
    with whether it stands beside an observed result (:func:`cell_texts`)."""
    out = []
    for cell in notebook(path.stem).cells:
        if cell.cell_type == "markdown":
            out.append((cell.source, False))
        else:
            out += cell_texts(cell.source)
    return out


def test_the_rule_tells_observed_from_proven():
    bad = "The Monte Carlo proves that every plant keeps the box precision."
    assert unqualified_claims(bad) == ["proves"]
    assert unqualified_claims("This run keeps the box precision, which is guaranteed.")
    for ok in (
        "The run keeps it: observed, not proven.",
        "No theorem covers the sampled loop; Theorem 1 is about the ideal law.",
        "The ball is a certificate of the run, not a bound proven in advance.",
        "Theorem 1 gives the ideal law a bounded reaching time.",  # no observed result named
    ):
        assert not unqualified_claims(ok), ok
    # the phrases this book once had: a strength of the design called "the proof" beside the
    # Monte Carlo's draws, and an assertion on the Monte Carlo commented as Theorem 1
    once = (
        "The VSC law's strength is the proof: X makes the reaching-time bound and the ultimate "
        "ball hold for every plant of the uncertainty box; the box precision it showed on every "
        "draw of the Monte Carlo is evidence on top of that, not a theorem."
    )
    assert unqualified_claims(once) == ["the proof"]
    comment = 'assert mc["vsc"].fraction_within == 1.0 and mc["vsc"].n_failed == 0  # Theorem 1\n'
    assert [unqualified_claims(*c) for c in cell_texts(comment)] == [[], [], ["Theorem 1"]]
    assert cell_texts("x = 1  # Theorem 1\n") == [("# Theorem 1", False)]


@pytest.mark.parametrize("path", PAGES, ids=lambda p: p.stem)
def test_no_observed_result_is_stated_as_proven_in_the_sources(path):
    found = [
        (claims, s)
        for text, observed in source_texts(path)
        for s in sentences(text)
        if (claims := unqualified_claims(s, observed))
    ]
    assert not found, "\n".join(f"{c}: {s[:200]}" for c, s in found)


def test_every_allowed_sentence_is_still_there():
    text = "\n".join(text for p in PAGES for text, _ in source_texts(p))
    flat = re.sub(r"\s+", " ", text)
    assert [a for a in ALLOWED if a not in flat] == []


_SKIP = re.compile(r"<(script|style)\b.*?</\1>", re.S | re.I)
_TAG = re.compile(r"<[^>]+>")


_XREF = re.compile(r'<a\b[^>]*class="reference internal"[^>]*>.*?</a>', re.S | re.I)
_MATH = re.compile(r"\\\((.*?)\\\)|\\\[(.*?)\\\]", re.S)
_QUOTES = str.maketrans({"\u201c": '"', "\u201d": '"', "\u2018": "'", "\u2019": "'"})


def page_text(page) -> str:
    """The visible text of a built page: scripts and styles dropped, internal cross-references
    (whose text is the title of their target) replaced by REF and MathJax by X as in the
    sources, typographic quotes made plain, tags removed."""
    raw = _SKIP.sub(" ", page.read_text(encoding="utf-8", errors="replace"))
    raw = _XREF.sub(" REF ", raw)
    raw = re.sub(r"<(p|div|li|h\d|tr|pre|br)\b", "\n\n<", raw, flags=re.I)
    text = html_lib.unescape(_TAG.sub(" ", raw))
    return _MATH.sub("X", text).translate(_QUOTES)


@pytest.mark.book
def test_no_observed_result_is_stated_as_proven_in_the_built_book(built_html):
    pages = [p for p in sorted(built_html.glob("book/*.html")) if p.stem[:2].isdigit()]
    assert len(pages) >= 15, "is the build complete?"
    found = [
        (p.name, claims, s)
        for p in pages
        for s in sentences(page_text(p))
        if (claims := unqualified_claims(s))
    ]
    assert not found, "\n".join(f"{n}: {c}: {s[:200]}" for n, c, s in found)
