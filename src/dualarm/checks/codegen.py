"""Print the kernels of :mod:`dualarm.checks.kernel_model` as numba-compiled Python or JavaScript.

``python -m dualarm.checks.codegen`` rewrites the modules of ``src/dualarm/model/generated/``,
one per group of terms (:data:`MODULES`: the arm's, the manifold's, the joint kinematics'), and
the same kernels as one ES module, ``src/dualarm/views/js/model.mjs``, which the browser kernel
``kernel.mjs`` beside it imports, and the wall problem's terms of
:mod:`dualarm.checks.wall_kernel_model` as ``wall_model.mjs``, which ``wall.mjs`` imports
(``--check`` only compares them all). Each kernel's
expressions go through sympy's common-subexpression elimination (``sympy.cse``) and are
printed as straight-line code: scalars in, one named tuple out (or entries written into arrays),
no allocation, no call but ``sqrt``. The operation count of each kernel (sympy's
``sympy.count_ops`` over the eliminated expressions) is printed into its docstring and
returned by :func:`operation_counts`.
"""

from __future__ import annotations

import argparse
import functools
import json
import re
import sys
import textwrap
from pathlib import Path

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter
from sympy.printing.pycode import PythonCodePrinter

from dualarm.base import validate as _validate
from dualarm.checks.kernel_model import Kernel, javascript_kernels, kernels
from dualarm.checks.wall_kernel_model import wall_kernels

__all__ = [
    "MODULES",
    "python_module",
    "javascript_module",
    "wall_javascript_module",
    "operation_counts",
    "generated_path",
    "javascript_path",
    "wall_javascript_path",
    "main",
]

#: The width the generated lines are wrapped to.
WIDTH = 99

#: The generated modules of ``dualarm.model.generated``: {module name: (what its terms are,
#: the kernels it holds, by name)}. Every kernel of :func:`dualarm.checks.kernel_model.kernels`
#: sits in exactly one, in the order of that tuple.
MODULES = {
    "arm_terms": (
        "The terms of one arm (J_i, J_i^{-1}, M_i, G_i and their rates, the pose)",
        ("arm_position_terms", "arm_rate_terms", "arm_jacobian_rate_terms", "arm_pose_terms"),
    ),
    "manifold_terms": (
        "The closed chain's terms on the manifold (the velocity map, H, C, G, the response)",
        ("manifold_velocity_terms", "manifold_dynamics_terms", "manifold_response_terms"),
    ),
    "joint_terms": (
        "The joint-space kinematics at a manifold state (J_q, J_q^{-1}, Jdot_q, A_i, Adot_i)",
        ("joint_kinematics_into",),
    ),
}


def _pow(printer, expr) -> str:
    """x**2 -> x*x, x**-1 -> 1/x, x**(1/2) -> sqrt(x), as a compiler would not dare to."""
    b, e = expr.as_base_exp()
    base = printer.parenthesize(b, sp.printing.precedence.PRECEDENCE["Pow"])
    sqrt = "math.sqrt" if isinstance(printer, PythonCodePrinter) else "Math.sqrt"
    if e == 2:
        return f"({base}*{base})"
    if e == 3:
        return f"({base}*{base}*{base})"
    if e == -1:
        return f"(1/{base})"
    if e == -2:
        return f"(1/({base}*{base}))"
    if e == sp.Rational(1, 2):
        return f"{sqrt}({printer.doprint(b)})"
    if e == -sp.Rational(1, 2):
        return f"(1/{sqrt}({printer.doprint(b)}))"
    raise ValueError(f"the kernels use no power {e} (in {expr})")


class _Python(PythonCodePrinter):
    def _print_Pow(self, expr, rational=False):
        return _pow(self, expr)

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"


class _JS(JavascriptCodePrinter):
    def _print_Pow(self, expr):
        return _pow(self, expr)

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"


@functools.cache
def _eliminated(kernel: Kernel):
    """(replacements, reduced outputs) of sympy's CSE over the kernel's outputs."""
    exprs = [sp.sympify(e) for _, e in kernel.outputs]
    return sp.cse(exprs, symbols=sp.numbered_symbols("e"), order="canonical")


def _count(kernel: Kernel) -> int:
    reps, reduced = _eliminated(kernel)
    return sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in reduced)


def operation_counts(javascript: bool = False, wall: bool = False) -> dict:
    """{kernel name: operations} (sympy's count_ops summed over the eliminated expressions:
    additions, subtractions, multiplications, divisions, negations and square roots) of the
    Python module's kernels, with ``javascript`` of the ES module's, with ``wall`` of the wall
    problem's ES module."""
    if wall:
        return {k.name: _count(k) for k in wall_kernels()}
    return {k.name: _count(k) for k in (javascript_kernels() if javascript else kernels())}


def _strip_outer(text: str) -> str:
    """``text`` without one pair of parentheses that encloses all of it."""
    if not (text.startswith("(") and text.endswith(")")):
        return text
    depth = 0
    for i, ch in enumerate(text):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if depth == 0 and i < len(text) - 1:
            return text
    return text[1:-1]


def _wrap(lhs: str, rhs: str, indent: str, end: str = "") -> list[str]:
    line = f"{indent}{lhs} = {rhs}{end}"
    if len(line) <= WIDTH:
        return [line]
    rhs = _strip_outer(rhs)
    body = textwrap.wrap(rhs, WIDTH - len(indent) - 4, break_long_words=False,
                         break_on_hyphens=False)  # fmt: skip
    return [f"{indent}{lhs} = (", *(f"{indent}    {b}" for b in body), f"{indent}){end}"]


def _used_fields(kernel: Kernel, reps, reduced) -> list[tuple[str, str]]:
    free = set()
    for _, e in reps:
        free |= {s.name for s in e.free_symbols}
    for e in reduced:
        free |= {s.name for s in e.free_symbols}
    used = []
    for arg, _, fields in kernel.records:
        used += [(arg, f) for f in fields if f"{arg}_{f}" in free]
    return used


def _python_kernel(kernel: Kernel) -> list[str]:
    reps, reduced = _eliminated(kernel)
    pr = _Python({"standard": "python3", "fully_qualified_modules": True})
    arrays = [a for a, _ in kernel.arrays]
    args = [*arrays, *kernel.scalars, *(a for a, _, _ in kernel.records)]
    head = f"def {kernel.name}({', '.join(args)}):"
    lines = ["@kernel(inline=False)"]
    lines += _wrap_signature(head)
    n = _count(kernel)
    lines += [f'    """{kernel.doc}', "", f"    {n} operations (sympy count_ops after CSE).",
              '    """']  # fmt: skip
    for arg, f in _used_fields(kernel, reps, reduced):
        lines.append(f"    {arg}_{f} = {arg}.{f}")
    for sym, e in reps:
        lines += _wrap(str(sym), pr.doprint(e), "    ")
    if kernel.record is not None:
        values = [pr.doprint(e) for e in reduced]
        lines.append(f"    return {kernel.record}(")
        for v in values:
            lines += textwrap.wrap(f"{v},", WIDTH, initial_indent=" " * 8,
                                   subsequent_indent=" " * 12, break_long_words=False,
                                   break_on_hyphens=False)  # fmt: skip
        lines.append("    )")
    else:
        for (name, _), e in zip(kernel.outputs, reduced, strict=True):
            lines += _wrap(name, pr.doprint(e), "    ")
    return lines


def _wrap_signature(head: str) -> list[str]:
    if len(head) <= WIDTH:
        return [head]
    name, _, rest = head.partition("(")
    body = textwrap.wrap(rest[:-2], WIDTH - 8)
    return [f"{name}(", *(f"    {b}" for b in body), "):"]


def _module_kernels(name: str) -> tuple:
    """The kernels of the generated module ``name`` (a key of :data:`MODULES`)."""
    if name not in MODULES:
        raise ValueError(f"name must be one of {sorted(MODULES)}, got {name!r}")
    wanted = MODULES[name][1]
    return tuple(k for k in kernels() if k.name in wanted)


def _records(ks) -> dict:
    """{record type: (fields, kernel that returns it)} of the kernels ``ks`` that return records."""
    return {k.record: (tuple(n for n, _ in k.outputs), k.name) for k in ks if k.record}


HEADER = '''"""{what}.

Generated: do not edit; regenerate with ``python -m dualarm.checks.codegen``.

Printed from the symbolic model :mod:`dualarm.checks.kernel_model` by
:mod:`dualarm.checks.codegen` (sympy {version}, common-subexpression elimination). Every kernel
takes scalars and named tuples of scalars and returns one named tuple (or writes into the
arrays it is given): nothing is allocated. :mod:`dualarm.model.manifold_plant` puts them together.
Internal (no name is public): the kernels take no checks, and only the compiled plant calls them.
"""
'''


def python_module(name: str) -> str:
    """The text of ``src/dualarm/model/generated/<name>.py`` (``name`` a key of :data:`MODULES`)."""
    generated_path(name)  # checks name
    ks = _module_kernels(name)
    recs = _records(ks)
    body = ["__all__: list[str] = []  # internal: the compiled plant's building blocks", ""]
    for rec, (fields, fn) in recs.items():
        body += ["", f"class {rec}(NamedTuple):", f'    """The outputs of :func:`{fn}`."""', ""]
        body += [f"    {f}: float" for f in fields]
        body.append("")
    for k in ks:
        body += ["", *_python_kernel(k), ""]
    text = "\n".join(body)
    std = (["import math"] if "math." in text else []) + (
        ["from typing import NamedTuple"] if recs else []
    )
    head = HEADER.format(what=MODULES[name][0], version=sp.__version__).rstrip("\n")
    out = [head, "", "from __future__ import annotations", ""]
    out += [*std, ""] if std else []
    out += ["from dualarm.base.jit import kernel", "", text]
    text = "\n".join(out).rstrip("\n") + "\n"
    return re.sub(r"\n{4,}", "\n\n\n", text)


def _free_names(reps, reduced) -> set[str]:
    free = set()
    for e in [*(e for _, e in reps), *reduced]:
        free |= {s.name for s in e.free_symbols}
    return free


def _js_kernel(kernel: Kernel, scalar_record: bool = False) -> list[str]:
    """The kernel as an ES function; with ``scalar_record`` its scalars are the fields of one
    record argument ``sc`` (a JavaScript engine passes a number to a function it does not inline
    as a new heap object, a record as a pointer)."""
    reps, reduced = _eliminated(kernel)
    pr = _JS()
    arrays = [a for a, _ in kernel.arrays]
    scalars = ["sc"] if scalar_record else list(kernel.scalars)
    args = [*arrays, *scalars, *(a for a, _, _ in kernel.records)]
    doc = kernel.doc
    if scalar_record:
        doc += " Scalars are the fields of sc."
    if kernel.record is not None:  # a loop passes the record it got before: no allocation
        args.append("out")
        doc += " Into out when given (a record of this function), else into a new record."
    lines = [f"/** {doc} ({_count(kernel)} operations) */",
             f"export function {kernel.name}({', '.join(args)}) {{"]  # fmt: skip
    if scalar_record:
        free = _free_names(reps, reduced)
        used = [name for name in kernel.scalars if name in free]
        if used:
            lines += _js_destructure(used, "sc")
    for arg, f in _used_fields(kernel, reps, reduced):
        lines.append(f"  const {arg}_{f} = {arg}.{f};")
    for sym, e in reps:
        lines.append(f"  const {sym} = {pr.doprint(e)};")
    if kernel.record is not None:
        fields = [n for n, _ in kernel.outputs]
        lines.append("  if (out === undefined) out = {};")
        lines += [f"  out.{f} = {pr.doprint(e)};" for f, e in zip(fields, reduced, strict=True)]
        lines.append("  return out;")
    else:
        shapes = dict(kernel.arrays)
        for (name, _), e in zip(kernel.outputs, reduced, strict=True):
            arr, idx = name[:-1].split("[")
            ii = [int(i) for i in idx.split(", ")]
            flat, stride = 0, 1
            for i, n in zip(reversed(ii), reversed(shapes[arr]), strict=True):
                flat += i * stride
                stride *= n
            lines.append(f"  {arr}[{flat}] = {pr.doprint(e)};")
    lines.append("}")
    return lines


JS_HEADER = """\
// The plant's and the controller's closed-form terms, generated: DO NOT EDIT.
// Regenerate with `python -m dualarm.checks.codegen` (sympy {version}, common-subexpression
// elimination), printed from the symbolic model dualarm.checks.kernel_model: the kernels of
// the modules of dualarm.model.generated and the arm regressor. A kernel's scalars are the
// fields of its first record, sc (named as in the Python kernel); the other records are plain
// objects with the fields of the Python named tuples; arrays are flat and row-major.
"""


def _js_constants() -> list[str]:
    """The loop's named numbers, from the Python modules that define them: the output row, the
    stop and manifold codes, the switching modes, the controller codes and the limits."""
    from dualarm.control.controllers import CONTROLLERS
    from dualarm.control.vsc import SAT, SGN
    from dualarm.model import params, plant
    from dualarm.model.arm import IK_SLACK
    from dualarm.model.manifold_plant import MANIFOLD_SINGULAR
    from dualarm.sim import result, scenario
    from dualarm.sim.period import JQ_CONDITION_LIMIT

    stops = ("COMPLETED", "NONFINITE", "FORCE_LIMIT", "LEFT_CIRCLE", "OUT_OF_REACH", "SINGULAR")
    consts = {f"STOP_{k}": getattr(result, f"STOP_{k}") for k in stops}
    consts["RUNNING"] = result.RUNNING
    consts.update({k: getattr(plant, k) for k in plant.__all__ if k.startswith("MANIFOLD_")})
    consts["MANIFOLD_SINGULAR"] = MANIFOLD_SINGULAR
    consts.update(SAT=SAT, SGN=SGN, IK_SLACK=IK_SLACK, JQ_CONDITION_LIMIT=JQ_CONDITION_LIMIT)
    consts.update({f"LAW_{name.upper()}": code for name, code in CONTROLLERS.items()})
    for mod, prefix in ((params, "GEOM_"), (params, "DIST_"), (scenario, "TRAJ_")):
        consts.update({k: getattr(mod, k) for k in mod.__all__ if k.startswith(prefix)})
    consts["ROW_WIDTH"] = result.ROW_WIDTH
    lines = ["// The loop's named numbers (dualarm.sim.result, dualarm.model, dualarm.control)."]
    lines += [f"export const {k} = {v!r};" for k, v in consts.items()]
    col = 0
    lines.append("/** The output row: [field, first column, columns] (ROW_LAYOUT). */")
    lines.append("export const ROW_LAYOUT = [")
    for name, width in result.ROW_LAYOUT:
        lines.append(f'  ["{name}", {col}, {width}],')
        col += width
    lines += ["];", ""]
    return lines


def _js_destructure(names: list[str], record: str) -> list[str]:
    """``const { a, b, ... } = record;`` wrapped at the module's width."""
    body = textwrap.wrap(", ".join(names), WIDTH - 4, break_long_words=False)
    if len(body) == 1 and len(f"  const {{ {body[0]} }} = {record};") <= WIDTH:
        return [f"  const {{ {body[0]} }} = {record};"]
    return ["  const {", *(f"    {b}" for b in body), f"  }} = {record};"]


def javascript_module() -> str:
    """The kernels of :func:`dualarm.checks.kernel_model.javascript_kernels` as an ES module
    (scalars and records are plain objects, arrays flat and row-major), after the loop's named
    numbers."""
    out = [JS_HEADER.format(version=sp.__version__), *_js_constants()]
    for k in javascript_kernels():
        out += [*_js_kernel(k, scalar_record=True), ""]
    return "\n".join(out)


WALL_JS_HEADER = """\
// The wall problem's model terms, generated: DO NOT EDIT.
// Regenerate with `python -m dualarm.checks.codegen` (sympy {version}, common-subexpression
// elimination), printed from the symbolic model dualarm.checks.wall_kernel_model (the Lagrange
// derivation of dualarm.checks.wall_symbolic in trig atoms and the wall frame). Records are plain
// objects; the tests hold every kernel against the Python wall model dualarm.wall.model.
"""


def _wall_js_constants() -> list[str]:
    """The wall loop's named numbers, from the Python modules that define them: the stop codes
    and their causes, the inverse-kinematics status, the controller and switching codes, the
    condition limit and the output row of :mod:`dualarm.wall.sim`."""
    from dualarm.wall import control, model, sim

    consts = {k: getattr(sim, k) for k in dir(sim) if k.startswith("STOP_") and k != "STOP_REASONS"}
    consts = dict(sorted(consts.items(), key=lambda kv: kv[1]))
    consts.update(IK_OK=model.IK_OK, IK_OUT_OF_REACH=model.IK_OUT_OF_REACH)
    consts.update({k: getattr(control, k) for k in control.__all__
                   if k.startswith(("CONTROLLER_", "SWITCH_"))})  # fmt: skip
    consts.update(J_CONDITION_LIMIT=sim.J_CONDITION_LIMIT, ROW_WIDTH=sim.ROW_WIDTH)
    lines = ["// The loop's named numbers (dualarm.wall.sim, .model, .control)."]
    lines += [f"export const {k} = {v!r};" for k, v in consts.items()]
    lines.append("/** Stop code -> cause (STOP_REASONS). */")
    lines.append("export const STOP_REASONS = {")
    lines += [f"  {code}: {json.dumps(text, ensure_ascii=False)}," for code, text in
              sim.STOP_REASONS.items()]  # fmt: skip
    lines.append("};")
    lines.append("/** The output row: [field, first column, columns] (ROW_LAYOUT). */")
    lines.append("export const ROW_LAYOUT = [")
    col = 0
    for name, width in sim.ROW_LAYOUT:
        lines.append(f'  ["{name}", {col}, {width}],')
        col += width
    lines += ["];", ""]
    return lines


def wall_javascript_module() -> str:
    """The kernels of :func:`dualarm.checks.wall_kernel_model.wall_kernels` as an ES module
    (records are plain objects), after the wall loop's named numbers."""
    out = [WALL_JS_HEADER.format(version=sp.__version__), *_wall_js_constants()]
    for k in wall_kernels():
        out += [*_js_kernel(k), ""]
    return "\n".join(out)


def generated_path(name: str) -> Path:
    """Where :func:`python_module` of ``name`` is written in the source tree."""
    _validate.instance(name, "name", str)
    if name not in MODULES:
        raise ValueError(f"name must be one of {sorted(MODULES)}, got {name!r}")
    return Path(__file__).resolve().parents[1] / "model" / "generated" / f"{name}.py"


def javascript_path() -> Path:
    """Where :func:`javascript_module` is written in the source tree (package data)."""
    return Path(__file__).resolve().parents[1] / "views" / "js" / "model.mjs"


def wall_javascript_path() -> Path:
    """Where :func:`wall_javascript_module` is written in the source tree (package data)."""
    return javascript_path().with_name("wall_model.mjs")


def main(argv=None) -> int:
    """Write (or with ``--check`` compare) the generated Python and JavaScript modules."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare only; exit 1 if one differs")
    args = ap.parse_args(argv)
    stale = 0
    targets = [(generated_path(name), python_module(name)) for name in MODULES]
    targets += [(javascript_path(), javascript_module()),
                (wall_javascript_path(), wall_javascript_module())]  # fmt: skip
    for path, text in targets:
        if args.check:
            same = path.exists() and path.read_text() == text
            print(f"{path}: {'up to date' if same else 'differs from the symbolic model'}")
            stale += not same
        else:
            path.write_text(text)
            print(f"wrote {path} ({text.count(chr(10))} lines)")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
