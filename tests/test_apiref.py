"""The generated API reference covers every public name and shows real docstrings."""

from dualarm.teaching.apiref import MODULES, api_markdown, public_names


def test_every_public_callable_is_documented():
    text = api_markdown()
    for module in MODULES:
        assert f"## `dualarm.{module}`" in text
        for name in public_names(module):
            assert f"### `{name}`" in text or not callable(
                getattr(__import__(f"dualarm.{module}", fromlist=[name]), name)
            ), (module, name)
    assert "(no docstring)" not in text


def test_kernels_show_their_python_signature_and_equation():
    text = api_markdown(["vsc"])
    assert "def control_torque(q, qd" in text
    assert "(33)" in text


def test_labels_are_unique_and_every_book_link_has_a_target():
    import re
    from pathlib import Path

    labels = re.findall(r"^\((api-[^)]*)\)=", api_markdown(), re.M)
    assert len(labels) == len(set(labels))
    book = Path(__file__).parents[1] / "book"
    used = set()
    for f in book.glob("*.md"):
        used |= set(re.findall(r"\{ref\}`[^`<]*<(api-[^>]*)>`", f.read_text(encoding="utf-8")))
    assert used and used <= set(labels), sorted(used - set(labels))
