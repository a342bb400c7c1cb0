"""Sphinx extension for the API reference: numba kernels and short cross-references.

* A model kernel is a numba dispatcher (``dualarm.base.jit.kernel``), which autodoc would not
  recognise as a function. :class:`KernelDocumenter` documents it as the Python function it
  compiles (``.py_func``): its signature and its docstring, as a ``py:function``.
* The docstrings name other functions by their short name (``:func:`simulate```) or by a
  partial path (``:func:`plant.manifold_state```). A reference the Python domain cannot resolve
  is looked up among the documented objects whose dotted name ends with it: one in the current
  module first, then one in the same package, then the only one in the whole reference. Anything
  else stays unresolved, which ``-n`` reports. A name re-exported by a package
  (``:func:`dualarm.simulate_batch```) resolves to the object where it is defined.
* A parameter or attribute type (``x : ndarray, shape (3,)``) that is not documented here
  (numpy, sympy: there is no inventory offline) stays text instead of a broken reference.
* A named tuple's fields are documented once, by the Attributes section of its docstring, not
  a second time as autodoc's "Alias for field number N".
* The API pages run autodoc inside ``{eval-rst}`` blocks, which myst-parser parses into a
  scratch document and then moves into the page (executablebooks/MyST-Parser#953): every node
  it made still names the scratch document as its own, and through that document's settings
  the whole build environment. Pickled with the page, that made each API page's doctree a copy
  of the environment (2-6 MB, unpickled again each time Sphinx reads the doctree: numbering
  the figures, resolving a numbered reference). :func:`adopt_eval_rst_nodes` gives those
  nodes the page's document.

The pages' stylesheet (``tools/static/dualarm.css``: long signatures, docstring code blocks and
the equation map's cells wrap) is added by ``tools/book_pages.py``.
"""

from __future__ import annotations

import importlib
import re
from typing import Any

from docutils import nodes
from sphinx import addnodes
from sphinx.addnodes import pending_xref
from sphinx.application import Sphinx
from sphinx.ext.autodoc import FunctionDocumenter


def _is_dispatcher(obj: Any) -> bool:
    return hasattr(obj, "py_func") and type(obj).__module__.startswith("numba")


class KernelDocumenter(FunctionDocumenter):
    """Documents a numba dispatcher as the Python function it compiles."""

    objtype = "kernel"
    directivetype = "function"
    priority = FunctionDocumenter.priority + 10

    @classmethod
    def can_document_member(cls, member: Any, membername: str, isattr: bool, parent: Any) -> bool:
        return _is_dispatcher(member)

    def import_object(self, raiseerror: bool = False) -> bool:
        ok = super().import_object(raiseerror)
        if ok and _is_dispatcher(self.object):
            self.object = self.object.py_func
        return ok


def _candidates(env, target: str, objtypes: tuple[str, ...]) -> list[str]:
    domain = env.get_domain("py")
    return sorted(
        name
        for name, obj in domain.objects.items()
        if (name == target or name.endswith("." + target)) and obj.objtype in objtypes
    )


def _defined_at(target: str) -> str | None:
    """``dualarm.simulate_batch`` -> ``dualarm.sim.batch.simulate_batch``, and
    ``dualarm.Scenario.controller`` -> ``dualarm.sim.scenario.Scenario.controller`` (re-exports)."""
    parts = target.split(".")
    for i in range(len(parts) - 1, 0, -1):
        try:
            module = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        obj = getattr(module, parts[i], None)
        obj = getattr(obj, "py_func", obj)
        home = getattr(obj, "__module__", None)
        qualname = getattr(obj, "__qualname__", None)
        if not (home and qualname) or home == module.__name__:
            return None
        return ".".join([home, qualname, *parts[i + 1 :]])
    return None


def _inside(node: nodes.Node, kind: type) -> bool:
    while node is not None:
        if isinstance(node, kind):
            return True
        node = node.parent
    return False


def resolve_short_reference(app: Sphinx, env, node: pending_xref, contnode: nodes.Element):
    """``missing-reference`` handler: resolve a short or partial Python name (module doc)."""
    if node.get("refdomain") != "py":
        return None
    # A type: in a signature, or in a typed field (":type x:", made with refspecific set;
    # the docstrings write no ":class:`.name`", the only other source of refspecific).
    is_type = bool(node.get("refspecific")) or _inside(node, addnodes.desc_signature)
    target = node["reftarget"].lstrip("~.")
    domain = env.get_domain("py")
    objtypes = tuple(domain.objtypes_for_role(node["reftype"]) or ())
    found = _candidates(env, target, objtypes)
    if not found and (home := _defined_at(target)):
        found = _candidates(env, home, objtypes)
    if len(found) > 1:
        module = node.get("py:module") or ""
        for scope in (module, module.rpartition(".")[0]):
            inside = [n for n in found if scope and n.startswith(scope + ".")]
            if len(inside) == 1:
                found = inside
                break
    if len(found) != 1:
        return contnode if is_type else None
    return domain.resolve_xref(
        env, node["refdoc"], app.builder, node["reftype"], found[0], node, contnode
    )


def skip_namedtuple_aliases(app, what, name, obj, skip, options):
    """``autodoc-skip-member``: the fields of a named tuple are in its Attributes section."""
    doc = getattr(obj, "__doc__", None) or ""
    return True if doc.startswith("Alias for field number") else None


_LITERAL = re.compile(r"(``.*?``|:math:`[^`]*`|`[^`]*`_?)")


def escape_bars(app, what, name, obj, options, lines) -> None:
    """``autodoc-process-docstring``: the docstrings write absolute values and norms the way the
    paper does, ``|s_i|``, which reStructuredText would read as substitution references; escape
    every ``|`` outside literals, roles and math."""
    for i, line in enumerate(lines):
        if "|" not in line:
            continue
        parts = _LITERAL.split(line)
        lines[i] = "".join(
            part if k % 2 else part.replace("|", "\\|") for k, part in enumerate(parts)
        )


def adopt_eval_rst_nodes(app: Sphinx, doctree: nodes.document) -> None:
    """``doctree-read``: every node of the page belongs to the page's document (module doc)."""
    for node in doctree.findall():
        if node.document is not doctree:
            node.document = doctree


def setup(app: Sphinx) -> dict[str, Any]:
    app.setup_extension("sphinx.ext.autodoc")
    app.add_autodocumenter(KernelDocumenter)
    app.connect("missing-reference", resolve_short_reference)
    app.connect("autodoc-skip-member", skip_namedtuple_aliases)
    app.connect("autodoc-process-docstring", escape_bars)
    app.connect("doctree-read", adopt_eval_rst_nodes)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
