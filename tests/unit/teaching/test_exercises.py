"""The result type of the exercise checks, its answer parsing, and the contract every checker of
every ``dualarm.teaching.*_checks`` module keeps: a CheckResult, never an exception."""

import importlib
import inspect
import pkgutil
import re

import numpy as np
import pytest

import dualarm.teaching
from dualarm.teaching import exercises as ex

CHECK_MODULES = sorted(
    info.name
    for info in pkgutil.iter_modules(dualarm.teaching.__path__, "dualarm.teaching.")
    if info.name.endswith("_checks")
)
CHECKERS = [
    (module, name)
    for module in CHECK_MODULES
    for name in importlib.import_module(module).__all__
    if name.startswith("check_")
]


def test_the_checkers_are_found():
    assert len(CHECK_MODULES) >= 8 and len(CHECKERS) >= 28


@pytest.mark.parametrize("module, name", CHECKERS)
def test_every_checker_returns_a_check_result(module, name):
    """One return type: a CheckResult for no answer and for a malformed one, never an exception."""
    check = getattr(importlib.import_module(module), name)
    required = [
        p
        for p in inspect.signature(check).parameters.values()
        if p.default is inspect.Parameter.empty
    ]
    unanswered = check(*[None] * len(required))
    assert isinstance(unanswered, ex.CheckResult) and not unanswered.answered
    assert not unanswered and unanswered.message
    malformed = check(*["not a number"] * len(required))
    assert isinstance(malformed, ex.CheckResult) and malformed.answered and not malformed


def test_checkers_are_named_for_what_they_check():
    names = [name for _, name in CHECKERS]
    assert not [n for n in names if re.search(r"_ch\d|_ex\d|\d_\d", n)]
    assert len(set(names)) == len(names), "two checkers of the same name"


@pytest.mark.parametrize("module", CHECK_MODULES)
def test_check_modules_stay_small(module):
    path = importlib.import_module(module).__file__
    with open(path, encoding="utf-8") as fh:
        assert sum(1 for _ in fh) <= 600, f"{module}: split it by concept"


def test_check_result_renders_markdown():
    assert "Right" in ex.CheckResult(True, "x")._repr_markdown_()
    assert "Not yet" in ex.CheckResult(False, "x")._repr_markdown_()
    assert "replace `None` by a number" in ex.no_answer("a number")._repr_markdown_()
    assert not ex.CheckResult(False, "x") and ex.CheckResult(True, "x")
    assert repr(ex.CheckResult(True, "x")) == "Right. x"


def test_answer_parsing():
    assert ex.as_float(2, "a number") == 2.0
    assert ex.as_float([2.5], "a number") == 2.5
    assert np.array_equal(ex.as_vector((1, 2), 2, "a pair"), [1.0, 2.0])
    for bad, why in (
        (None, "No answer"),
        ("x", "Expected"),
        ([1, 2], "2 numbers"),
        (float("nan"), "finite"),
    ):
        res = ex.as_float(bad, "a number")
        assert isinstance(res, ex.CheckResult) and not res and why in res.message
    assert not ex.as_float(None, "a number").answered


def test_compare_vector_names_the_entries_that_are_off():
    right = ex.compare_vector(np.array([1.0, 2.0]), [1.0, 2.0], 1e-3, 0.0, ["a", "b"], "hint")
    assert right and "matches" in right.message
    wrong = ex.compare_vector(np.array([1.0, 3.0]), [1.0, 2.0], 1e-3, 0.0, ["a", "b"], "hint")
    assert not wrong and "b = 3" in wrong.message and "hint" in wrong.message
    assert ex.format_vector([1.23456, 0.0]) == "[1.2346 0.    ]"


def test_misconception_names_the_first_wrong_value_the_answer_matches():
    wrongs = ((2.0, "twice"), (3.0, "three times"), (2.001, "near twice"))
    assert ex.misconception(2.0005, 1.0, wrongs, rel_tol=1e-3) == "twice"
    assert ex.misconception(3.0, 1.0, wrongs, rel_tol=1e-3) == "three times"
    assert ex.misconception(5.0, 1.0, wrongs, rel_tol=1e-3) is None


def test_misconception_never_calls_a_right_answer_wrong():
    """A wrong value within the tolerance of the right one is passed over: the answer 1.0 is
    not explained by the mistake whose value coincides with it."""
    wrongs = ((1.0005, "a slip that lands on the answer"), (2.0, "twice"))
    assert ex.misconception(1.0, 1.0, wrongs, rel_tol=1e-3) is None
    assert ex.misconception(2.0, 1.0, wrongs, rel_tol=1e-3) == "twice"
    assert ex.misconception(0.0, 0.0, ((1e-16, "zero"),), rel_tol=1e-3, abs_tol=1e-15) is None
