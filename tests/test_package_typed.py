"""Every public function of the package is typed and documented (issue #12).

Walks the source with ``ast`` (no import, so nothing runs): each module-level function
whose name and module are public (or that a public package re-exports from a private
module) has an annotation on every argument and on its return, and a numpydoc docstring
with a ``Parameters`` section when it takes arguments and a ``Returns`` section when it
returns something.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "dppla_bench"

def _public_modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        if any(p.startswith("_") and p != "__init__.py" for p in rel.parts):
            continue
        yield rel


def _public_functions(rel):
    tree = ast.parse((PACKAGE / rel).read_text(), filename=str(rel))
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
            yield node


def _arguments(fn):
    a = fn.args
    return [*a.posonlyargs, *a.args, *a.kwonlyargs, *(x for x in (a.vararg, a.kwarg) if x is not None)]


def _problems(fn):
    out = [f"argument {x.arg!r} has no annotation" for x in _arguments(fn) if x.annotation is None]
    if fn.returns is None:
        out.append("no return annotation")
    doc = ast.get_docstring(fn)
    if not doc:
        return out + ["no docstring"]
    if _arguments(fn) and "Parameters\n----------" not in doc:
        out.append("docstring has no Parameters section")
    returns_none = isinstance(fn.returns, ast.Constant) and fn.returns.value is None
    if not returns_none and "Returns\n-------" not in doc and "Yields\n------" not in doc:
        out.append("docstring has no Returns section")
    return out


MODULES = list(_public_modules())


def _reexported():
    """Functions of private modules that a public package re-exports (``from ._x import f``)."""
    for rel in MODULES:
        if rel.name != "__init__.py":
            continue
        for node in ast.parse((PACKAGE / rel).read_text()).body:
            if isinstance(node, ast.ImportFrom) and node.level == 1 and (node.module or "").startswith("_"):
                source = rel.parent / (node.module.replace(".", "/") + ".py")
                names = {a.name for a in node.names}
                yield from ((source, fn) for fn in _public_functions(source) if fn.name in names)


def test_the_walk_sees_the_package():
    names = {str(m) for m in MODULES}
    assert {"cli.py", "keys/reconstruct.py", "data/gestures/synthetic.py", "study/pipeline/sweeps.py"} <= names
    assert {"methods/dppla.py", "keys/selection.py", "study/reporting/bench.py", "study/reporting/report.py", "keys/core.py"} <= names
    assert sum(1 for m in MODULES for _ in _public_functions(m)) > 100


@pytest.mark.parametrize("rel", MODULES, ids=str)
def test_public_functions_typed_and_documented(rel):
    bad = [f"{rel}:{fn.lineno} {fn.name}: {p}" for fn in _public_functions(rel) for p in _problems(fn)]
    assert not bad, "\n".join(bad)


def test_reexported_functions_typed_and_documented():
    found = list(_reexported())
    assert {"fig3_summary", "save", "verdicts_markdown"} <= {fn.name for _, fn in found}
    bad = [f"{rel}:{fn.lineno} {fn.name}: {p}" for rel, fn in found for p in _problems(fn)]
    assert not bad, "\n".join(bad)


def test_the_check_finds_a_bare_function():
    fn = ast.parse("def f(x, *a, k=1, **kw):\n    return x\n").body[0]
    assert _problems(fn) == [f"argument {n!r} has no annotation" for n in ("x", "k", "a", "kw")] + [
        "no return annotation", "no docstring"]
    doc = '"""G.\n\n    Parameters\n    ----------\n    x : int\n    """'
    ok = ast.parse(f"def g(x: int) -> None:\n    {doc}\n")
    assert _problems(ok.body[0]) == []
