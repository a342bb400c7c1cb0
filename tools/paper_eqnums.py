"""Sphinx extension: equations labelled ``eq-N`` carry the paper's number N.

The book labels every equation of the paper with its number in the paper (``eq-13`` is the
paper's (13)), once, in the chapter that introduces it, and cross-references it with
``{eq}`eq-13``` everywhere else. Sphinx would number labelled equations by their order in each
page, so the paper's (13) might show as (3.7) and a reader could not match the book with the
paper. This extension replaces the math domain's numbering:

* a label ``eq-<digits>`` gets the number ``<digits>``, both beside the equation and in every
  reference to it;
* any other label (an equation the paper does not number) gets ``<chapter>.<letter>``, e.g.
  ``1.a`` for the first such equation of ``book/01_...md``, which cannot collide with the
  paper's integers.

A label used twice is still an error (Sphinx's "duplicate label of equation" warning), which is
what keeps "label each equation once" true under ``-W``. Set ``math_numfig: false`` in the
Sphinx config (numbers come from here, not from the table of contents).
"""

from __future__ import annotations

import re
import string
from typing import Any

from sphinx.domains.math import MathDomain
from sphinx.locale import __
from sphinx.util import logging

logger = logging.getLogger(__name__)

PAPER_LABEL = re.compile(r"^eq-(\d+)$")


def _chapter_prefix(docname: str) -> str:
    base = docname.rsplit("/", 1)[-1]
    m = re.match(r"^(\d+)", base)
    return f"{int(m.group(1))}." if m else ""


class PaperMathDomain(MathDomain):
    """The math domain with the paper's equation numbers (see the module docstring)."""

    def note_equation(self, docname: str, labelid: str, location: Any = None) -> None:
        if labelid in self.equations:
            other = self.equations[labelid][0]
            logger.warning(
                __("duplicate label of equation %s, other instance in %s"),
                labelid,
                other,
                location=location,
            )
        m = PAPER_LABEL.match(labelid)
        if m:
            number: int | str = int(m.group(1))
        else:
            k = self.env.new_serialno("paper-eqnums-other")
            letters = string.ascii_lowercase
            tag = letters[k % 26] * (k // 26 + 1)
            number = f"{_chapter_prefix(docname)}{tag}"
        self.equations[labelid] = (docname, number)


def setup(app):
    app.add_domain(PaperMathDomain, override=True)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
