"""Self-checks for the exercises of the book: the result type and the answer parsing they share.

Each chapter's checkers live in a module named for the concept they check
(:mod:`dualarm.teaching.problem_checks`, :mod:`~dualarm.teaching.arm_checks`,
:mod:`~dualarm.teaching.chain_checks`, :mod:`~dualarm.teaching.forceloop_checks`,
:mod:`~dualarm.teaching.reaching_checks`, :mod:`~dualarm.teaching.precision_checks`,
:mod:`~dualarm.teaching.robustness_checks`, :mod:`~dualarm.teaching.sliding1d_checks`). Each
``check_*`` function takes the reader's answer, compares it with the value computed by
``dualarm`` (within a stated tolerance) and returns a :class:`CheckResult`: truthy when the answer
is right, and shown in a notebook as one line that says *right* or *wrong* and why. The functions
never raise on a malformed answer: they say what shape of answer they expected instead (the
helpers below do the parsing).

The expected values are computed from the library's parameter classes (so a chapter and its
check cannot drift apart); each checker module's tests pin them to numbers worked out by hand.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import isclose

import numpy as np

__all__ = [
    "CheckResult",
    "no_answer",
    "as_vector",
    "as_float",
    "format_vector",
    "compare_vector",
    "misconception",
]


@dataclass(frozen=True)
class CheckResult:
    """Outcome of an exercise check: ``correct`` and a one-line explanation ``message``."""

    correct: bool
    message: str
    answered: bool = True

    def __bool__(self) -> bool:
        return self.correct

    def __repr__(self) -> str:
        return ("Right. " if self.correct else "Not yet. ") + self.message

    def _repr_markdown_(self) -> str:
        if not self.answered:
            return f"✏️ {self.message}"
        mark = "✅ **Right.**" if self.correct else "❌ **Not yet.**"
        return f"{mark} {self.message}"


def no_answer(what: str) -> CheckResult:
    """The result for an exercise not answered yet: says to replace ``None`` by ``what``."""
    return CheckResult(False, f"No answer yet: replace `None` by {what}.", answered=False)


def as_vector(answer, n: int, what: str):
    """``answer`` as a float array of length ``n``, or a CheckResult that explains the problem."""
    if answer is None:
        return no_answer(what)
    try:
        a = np.asarray(answer, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        return CheckResult(False, f"Expected {what}, got {answer!r}.")
    if a.size != n:
        return CheckResult(False, f"Expected {what} ({n} numbers), got {a.size} numbers.")
    if not np.all(np.isfinite(a)):
        return CheckResult(False, f"Expected finite numbers for {what}, got {a}.")
    return a


def as_float(answer, what: str):
    """``answer`` as one float, or a CheckResult that explains the problem (see
    :func:`as_vector`)."""
    a = as_vector(answer, 1, what)
    return a if isinstance(a, CheckResult) else float(a[0])


def format_vector(v) -> str:
    """``v`` printed with four significant digits, for a check's message."""
    return np.array2string(np.asarray(v, dtype=float), precision=4, suppress_small=True)


def compare_vector(a, expected, rtol: float, atol: float, names, hint: str) -> CheckResult:
    """Compare the answer ``a`` with ``expected`` entry by entry (``math.isclose`` with ``rtol``,
    ``atol``); a wrong answer names the entries that are off (``names``) and adds ``hint``."""
    expected = np.asarray(expected, dtype=float)
    bad = [
        i
        for i in range(expected.size)
        if not isclose(a[i], expected[i], rel_tol=rtol, abs_tol=atol)
    ]
    if not bad:
        return CheckResult(
            True, f"{format_vector(a)} matches {format_vector(expected)} (rel. tol. {rtol:g})."
        )
    wrong = ", ".join(f"{names[i]} = {a[i]:.4g}" for i in bad)
    return CheckResult(False, f"{wrong} {'is' if len(bad) == 1 else 'are'} off. {hint}")


def misconception(value: float, right: float, wrongs, rel_tol: float, abs_tol: float = 0.0):
    """The reason for the first ``(wrong, why)`` of ``wrongs`` that the answer ``value`` matches
    (``math.isclose`` with ``rel_tol`` and ``abs_tol``), or None.

    A wrong value that the right answer ``right`` matches as well is passed over, so that a
    right answer is never explained as a mistake, whatever the exercise's numbers are.
    """
    for wrong, why in wrongs:
        close = isclose(value, wrong, rel_tol=rel_tol, abs_tol=abs_tol)
        if close and not isclose(wrong, right, rel_tol=rel_tol, abs_tol=abs_tol):
            return why
    return None
