"""The package's shape: one layer per folder, imports only downwards, no cycle, no
private name borrowed across packages, and the README says where things live.

Walks the sources with ``ast`` (nothing is imported), resolving relative imports,
so that an import inside a function counts as much as one at the top.
"""

import ast
import re
import subprocess

import pytest

from conftest import ROOT

PACKAGE = ROOT / "src" / "dppla_bench"
NAME = "dppla_bench"
#: what the package's top level may hold besides packages
TOP_MODULES = {"__init__.py", "errors.py", "cli.py", "utils.py"}
#: the layers, bottom first: a module may import its own layer and those below
LAYERS = ("errors", "utils", "signals", "methods", "data", "keys", "compression", "figures", "study", "cli")
RANK = {"errors": 0, "utils": 0, "signals": 1, "methods": 2, "data": 3, "keys": 4, "compression": 5, "figures": 6,
        "study": 7, "cli": 8}
#: the study's own layers, bottom first (its top-level ``__init__`` re-exports the science)
STUDY_RANK = {"science": 0, "claims": 0, "pipeline": 1, "analyses": 2, "reporting": 3}


def _module_name(path):
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _package_of(module):
    """The package a module lives in (itself for a package's ``__init__``)."""
    return module if MODULES[module].name == "__init__.py" else module.rsplit(".", 1)[0]


def imports(module, top_only=False):
    """``(target module, imported name or None)`` of every import of ``dppla_bench`` in a
    module (only those at the module's top level with ``top_only``)."""
    tree = ast.parse(MODULES[module].read_text(), filename=str(MODULES[module]))
    out = []
    for node in (tree.body if top_only else ast.walk(tree)):
        if isinstance(node, ast.Import):
            out += [(a.name, None) for a in node.names if a.name.split(".")[0] == NAME]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = _package_of(module).split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != NAME:
                continue
            for a in node.names:
                sub = f"{target}.{a.name}"
                out.append((sub, None) if sub in MODULES else (target, a.name))
    return out


def _layer(module):
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def test_the_top_level_holds_packages_and_four_modules():
    files = {p.name for p in PACKAGE.iterdir() if p.is_file() and p.suffix == ".py"}
    assert files == TOP_MODULES
    packages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    assert packages == {name for name, rank in RANK.items() if name not in ("errors", "utils", "cli")}
    for p in PACKAGE.iterdir():
        assert p.suffix == ".py" or (p / "__init__.py").is_file() or p.name in ("__pycache__",), p


def test_the_walk_resolves_relative_imports():
    got = imports("dppla_bench.study.reporting.judge")
    assert ("dppla_bench.study.claims", None) in got and ("dppla_bench.methods", "exact_method") in got
    assert ("dppla_bench.errors", "InputError") in imports("dppla_bench.signals.validation")


@pytest.mark.parametrize("module", [m for m in MODULES if m != NAME])
def test_no_import_from_a_layer_above(module):
    mine = RANK[_layer(module)]
    above = [t for t, _ in imports(module) if t != NAME and RANK[_layer(t)] > mine]
    assert not above, f"{module} (layer {_layer(module)}) imports from above: {above}"


def _study_layer(module):
    parts = module.split(".")
    return parts[2] if len(parts) > 2 and parts[1] == "study" else None


def test_the_study_holds_its_layers_and_no_loose_module():
    study = PACKAGE / "study"
    assert {p.name for p in study.iterdir() if p.suffix == ".py"} == {"__init__.py"}
    assert {p.name for p in study.iterdir() if (p / "__init__.py").is_file()} == set(STUDY_RANK)


@pytest.mark.parametrize("module", [m for m in MODULES if _study_layer(m)])
def test_no_study_layer_imports_a_study_layer_above(module):
    mine = STUDY_RANK[_study_layer(module)]
    above = sorted({t for t, _ in imports(module) if _study_layer(t) and STUDY_RANK[_study_layer(t)] > mine})
    assert not above, f"{module} (study layer {_study_layer(module)}) imports from above: {above}"


@pytest.mark.parametrize("module", [m for m in MODULES if _study_layer(m) in ("science", "claims")])
def test_the_science_and_the_claims_do_not_know_each_other(module):
    other = {"science": "claims", "claims": "science"}[_study_layer(module)]
    bad = sorted({t for t, _ in imports(module) if _study_layer(t) == other})
    assert not bad, f"{module} imports {bad}"


def test_the_study_layer_check_sees_a_back_arrow():
    assert _study_layer("dppla_bench.study.pipeline.runs") == "pipeline"
    assert _study_layer("dppla_bench.study") is None and _study_layer("dppla_bench.keys.core") is None
    assert STUDY_RANK["pipeline"] > STUDY_RANK["science"]


def _cycle():
    graph = {m: sorted({t for t, _ in imports(m) if t in MODULES and t != m}) for m in MODULES}
    state, stack = {}, []

    def visit(m):
        state[m] = "open"
        stack.append(m)
        for t in graph[m]:
            if state.get(t) == "open":
                return stack[stack.index(t):] + [t]
            if t not in state and (found := visit(t)):
                return found
        stack.pop()
        state[m] = "done"
        return None

    for m in graph:
        if m not in state and (found := visit(m)):
            return found
    return None


def test_no_import_cycle():
    assert _cycle() is None, " -> ".join(_cycle())


def _private_owner(target, name):
    """The package owning the first private part of ``target[.name]``, or None."""
    parts = target.split(".") + ([name] if name else [])
    for k, part in enumerate(parts):
        if part.startswith("_") and not part.startswith("__"):
            owner = ".".join(parts[:k])
            # a private name defined in a module belongs to that module's package
            return owner if owner not in MODULES or MODULES[owner].name == "__init__.py" else owner.rsplit(".", 1)[0]
    return None


@pytest.mark.parametrize("module", list(MODULES))
def test_no_private_name_imported_from_another_package(module):
    here = _package_of(module)
    bad = []
    for target, name in imports(module):
        owner = _private_owner(target, name)
        if owner is not None and not (here == owner or here.startswith(owner + ".")):
            bad.append(f"{target}{'.' + name if name else ''}")
    assert not bad, f"{module} imports private names of another package: {bad}"


def test_the_private_check_finds_a_borrowed_name():
    assert _private_owner("dppla_bench.methods._engine", None) == "dppla_bench.methods"
    assert _private_owner("dppla_bench.methods", "_engine") == "dppla_bench.methods"
    assert _private_owner("dppla_bench.data.gestures._minjerk", "_superpose") == "dppla_bench.data.gestures"
    assert _private_owner("dppla_bench.keys.selection", "select_targets") is None


def _readme_section():
    text = (ROOT / "README.md").read_text()
    m = re.search(r"^## Where things live\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    assert m, "the README has no '## Where things live' section"
    return m.group(1)


def test_the_readme_says_where_every_package_lives():
    section = _readme_section()
    packages = sorted(_module_name(p.parent / "__init__.py")[len(NAME) + 1:].replace(".", "/")
                      for p in PACKAGE.rglob("__init__.py") if p.parent != PACKAGE)
    missing = [p for p in packages if f"`{p}/`" not in section]
    assert not missing, f"the README's 'Where things live' does not name {missing}"
    for top in sorted(TOP_MODULES - {"__init__.py"}):
        assert f"`{top}`" in section, top


def test_the_readme_says_what_every_top_level_folder_holds():
    section = _readme_section()
    # the repository's own folders: tracked by git (a build's or a run's output is not)
    listed = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    tracked = sorted({ln.split("/", 1)[0] for ln in listed.splitlines() if "/" in ln} - {"src"})
    tracked = [f for f in tracked if not f.startswith(".")]
    missing = [f for f in tracked if f"`{f}/`" not in section]
    assert not missing, f"the README's 'Where things live' does not name the folders {missing}"


@pytest.mark.parametrize("module", [m for m in MODULES if _layer(m) in ("signals", "methods", "keys")])
def test_the_lower_layers_import_at_the_top_only(module):
    """No import inside a function to hide a cycle in the layers below the data."""
    inner = set(imports(module)) - set(imports(module, top_only=True))
    assert not inner, f"{module} imports {sorted(inner)} inside a function"


def test_the_keys_facade_is_above_its_parts():
    """``error_bounded`` is built on the primitive (``core``), not on the facade."""
    deps = {m: {t for t, _ in imports(m) if t.startswith(f"{NAME}.keys")} for m in MODULES
            if m.startswith(f"{NAME}.keys.")}
    assert f"{NAME}.keys.selection" not in deps[f"{NAME}.keys.error_bounded"] | deps[f"{NAME}.keys.core"]
    assert f"{NAME}.keys.error_bounded" not in deps[f"{NAME}.keys.core"]


def _exact_literals(module):
    tree = ast.parse(MODULES[module].read_text())
    registry = [n for n in tree.body if isinstance(n, ast.AnnAssign) and getattr(n.target, "id", "") == "REGISTRY"]
    skip = {id(c) for n in registry for c in ast.walk(n)}
    return [n.lineno for n in ast.walk(tree) if isinstance(n, ast.Constant) and n.value == "dppla"
            and id(n) not in skip]


@pytest.mark.parametrize("module", [m for m in MODULES if m != f"{NAME}.methods.dppla"])
def test_the_exact_method_is_never_named_literally(module):
    """The exact method is the spec whose role is "exact" (``methods.exact_method()``)."""
    assert not _exact_literals(module), f"{module}: 'dppla' at lines {_exact_literals(module)}"


#: test modules named after a folder of the repository rather than a module
OUTSIDE_THE_PACKAGE = ("package", "workflow", "resources")


def _tested_module(test_name):
    """The longest module or package path of ``dppla_bench`` that a test module's name
    starts with (``test_keys_spline_keys`` -> ``keys.spline_keys``), or None."""
    words = test_name[len("test_"):].split("_")
    for k in range(len(words), 0, -1):
        for cut in _dotted(words[:k]):
            if f"{NAME}.{cut}" in MODULES:
                return cut
    return None


def _dotted(words):
    """Every way of joining words by "_" or "." (a module name may hold "_")."""
    if len(words) == 1:
        return [words[0]]
    return [f"{words[0]}{sep}{rest}" for rest in _dotted(words[1:]) for sep in ("_", ".")]


def test_tests_mirror_the_package():
    """Each test module is named after the module or package it tests (or the workflow,
    the resources, the package as a whole), and every package and every public
    top-level module has a test module of its own."""
    tests = sorted(p.stem for p in (ROOT / "tests").glob("test_*.py"))
    stray = [t for t in tests if _tested_module(t) is None
             and t[len("test_"):].split("_")[0] not in OUTSIDE_THE_PACKAGE]
    assert not stray, f"test modules named after no module of the package: {stray}"
    tested = {_tested_module(t) for t in tests}
    packages = {m[len(NAME) + 1:] for m, p in MODULES.items() if p.name == "__init__.py" and m != NAME}
    wanted = {p for p in packages if not p.split(".")[-1].startswith("_")} | {"cli"}
    untested = sorted(p for p in wanted if not any(t == p or t.startswith(p + ".") for t in tested if t))
    assert not untested, f"no test module is named after {untested}"


def test_the_mirror_check_reads_names_with_underscores():
    assert _tested_module("test_keys_spline_keys") == "keys.spline_keys"
    assert _tested_module("test_signals_correlation_bootstrap") == "signals.correlation"
    assert _tested_module("test_data_gestures_readers_fuzz") == "data.gestures"
    assert _tested_module("test_smooth") is None


def test_numba_kernels_live_in_private_modules():
    """A module with ``@njit`` is private (its name or a folder starts with ``_``): the
    public functions check their input and call the kernels."""
    public = [m for m, p in MODULES.items()
              if "@njit" in p.read_text() and not any(part.startswith("_") and not part.startswith("__")
                                                     for part in m.split("."))]
    assert not public, f"numba kernels in public modules: {public}"
