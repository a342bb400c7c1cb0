"""A plain API reference generated from the docstrings, for the book's reference chapter.

Sphinx autodoc would parse the numpydoc docstrings as reStructuredText, where the paper's
notation (|s_i|, *, _) is markup; here each docstring is shown verbatim instead, under the
function's signature, module by module, in the order of each module's ``__all__``.
"""

from __future__ import annotations

import importlib
import inspect

__all__ = ["MODULES", "public_names", "documented", "api_markdown", "label"]

#: The modules of the reference, in the order of the paper.
MODULES = (
    "params",
    "arm",
    "closed_chain",
    "reduced",
    "plant",
    "checks.symbolic",
    "checks.threebody",
    "scenario",
    "vsc",
    "simulate",
    "bounds",
    "forceloop",
    "chattering",
    "montecarlo",
    "analysis",
    "checks.compare",
    "teaching.tables",
    "teaching.exercises",
    "views.plots",
    "views.modelplots",
    "views.drawing",
    "views.diagrams",
    "views.style",
    "views.widgets",
    "views.static_explorer",
    "views.scene3d",
    "teaching.eqmap",
    "teaching.apiref",
)


def documented(module: str, name: str) -> bool:
    """Whether ``dualarm.<module>.<name>`` has an entry (a label) on the API page."""
    obj = getattr(importlib.import_module(f"dualarm.{module}"), name, None)
    return obj is not None and (callable(obj) or inspect.isclass(obj))


def public_names(module: str) -> list[str]:
    """The names in ``dualarm.<module>.__all__`` (or its public callables if it has none)."""
    mod = importlib.import_module(f"dualarm.{module}")
    names = getattr(mod, "__all__", None)
    if names is None:
        names = [
            n
            for n, v in vars(mod).items()
            if not n.startswith("_")
            and callable(v)
            and getattr(v, "__module__", "") == mod.__name__
        ]
    return list(names)


def label(module: str, name: str) -> str:
    """The cross-reference label of ``dualarm.<module>.<name>`` on the API page."""
    # Sphinx lowercases labels: mark capitals so that Replay and replay stay apart
    tail = "".join(f"-{c.lower()}" if c.isupper() else c for c in name)
    return f"api-{module.replace('.', '-')}-{tail}"


def _signature(obj) -> str:
    target = getattr(obj, "py_func", obj)  # numba dispatchers: the Python function
    try:
        sig = inspect.signature(target)
    except (TypeError, ValueError):
        return ""
    bare = [p.replace(annotation=inspect.Parameter.empty) for p in sig.parameters.values()]
    return str(sig.replace(parameters=bare, return_annotation=inspect.Signature.empty))


def api_markdown(modules=MODULES) -> str:
    """Markdown: a section per module, its docstring's first paragraph, and each public name with
    its signature and full docstring (verbatim)."""
    out = []
    for name in modules:
        mod = importlib.import_module(f"dualarm.{name}")
        summary = (inspect.getdoc(mod) or "").split("\n\n")[0].replace("\n", " ")
        out.append(f"## `dualarm.{name}`\n\n{summary}\n")
        for attr in public_names(name):
            obj = getattr(mod, attr)
            if not (callable(obj) or inspect.isclass(obj)):
                continue
            doc = inspect.getdoc(getattr(obj, "py_func", obj)) or "(no docstring)"
            kind = "class" if inspect.isclass(obj) else "def"
            out.append(
                f"({label(name, attr)})=\n### `{attr}`\n\n```text\n{kind} {attr}"
                f"{_signature(obj)}\n\n{doc}\n```\n"
            )
    return "\n".join(out)
