"""The method specs and the registry: everything that lists or configures methods
follows from them, and a new method is one module and one registry line."""

import dataclasses
import inspect
import json
import os
import shutil
import subprocess
import sys
import typing

import numpy as np
import pandas as pd
import pytest
import yaml

import dppla_bench as db
from conftest import ROOT, study_config
from dppla_bench import methods
from dppla_bench.study.reporting import readme
from dppla_bench.errors import InputError
from dppla_bench.methods import REGISTRY, SPECS
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study import method_options
from workflow_support import copy_workflow, run_snakemake

SCHEMA_FILE = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DIFF = {"method": "savgol", "params": {"window_s": 0.2, "polyorder": 3}}


def _walk(n=120, d=3, seed=0):
    return np.cumsum(np.random.default_rng(seed).normal(size=(n, d)), axis=0)


def test_every_method_module_is_registered_once_under_its_own_name():
    modules = sorted(p.stem for p in (ROOT / "src" / "dppla_bench" / "methods").glob("*.py")
                     if not p.stem.startswith("_") and p.stem not in ("base", "costs"))
    assert sorted(REGISTRY) == modules and len(set(REGISTRY)) == len(REGISTRY)
    assert list(SPECS) == list(REGISTRY) == list(db.METHODS)
    assert all(db.METHODS[m] is SPECS[m].select for m in SPECS)
    assert [s.role for s in SPECS.values()].count("exact") == 1 and SPECS["dppla"].role == "exact"


@pytest.mark.parametrize("name", list(SPECS))
def test_options_are_typed_bounded_documented_and_the_select_defaults(name):
    spec = SPECS[name]
    assert dataclasses.is_dataclass(spec.options) and spec.options.__dataclass_params__.frozen
    sig = inspect.signature(spec.select).parameters
    hints = typing.get_type_hints(spec.options)
    for f in dataclasses.fields(spec.options):
        assert f.metadata["description"].strip(), f.name
        assert f"    {f.name} : {hints[f.name].__name__}" in spec.options.__doc__, f.name  # numpydoc Attributes
        assert sig[f.name].default == spec.defaults()[f.name], f.name  # the select's own default
        assert type(spec.defaults()[f.name]) is hints[f.name], f.name
    assert spec.summary and spec.role in ("exact", "relaxed", "baseline")


@pytest.mark.parametrize("name", list(SPECS))
def test_the_bounds_of_every_option_are_enforced_by_select_targets(name):
    spec = SPECS[name]
    X = _walk()
    assert len(db.select_targets(X, 20, name, **spec.defaults())) == 20  # the defaults are valid
    for f in dataclasses.fields(spec.options):
        m, default = f.metadata, spec.defaults()[f.name]
        for bound in ("minimum", "exclusive_minimum"):
            if m[bound] is not None:
                below = m[bound] - (1 if isinstance(default, int) else 1e-9) * (bound == "minimum")
                with pytest.raises(InputError, match=f"{name}: {f.name} must be"):
                    db.select_targets(X, 20, name, **{f.name: type(default)(below)})
        if isinstance(default, bool):
            with pytest.raises(InputError, match=f"{f.name} must be a bool"):
                db.select_targets(X, 20, name, **{f.name: "yes"})
    with pytest.raises(InputError, match=f"method {name!r} has no option 'nope'"):
        db.select_targets(X, 20, name, nope=1)


@pytest.mark.parametrize("name", list(SPECS))
def test_traits_say_what_the_select_takes(name):
    spec = SPECS[name]
    X = _walk()
    base = db.select_targets(X, 20, name, **method_options(name, {}, fs=120.0, differentiation=DIFF))
    params = inspect.signature(spec.select).parameters
    assert ({"curve", "V"} <= set(params)) == spec.smooth  # a smooth method takes a curve
    if spec.smooth:  # the linear curve is the default
        Xc = np.ascontiguousarray(X - X.mean(axis=0))
        assert np.array_equal(spec.select(Xc, 20, curve="linear", **spec.defaults()), base)
    opts = method_options(name, {}, fs=100.0, differentiation=DIFF)
    assert set(opts) == set(spec.study_inputs)  # the study passes exactly what the spec asks for
    if "fs" in spec.study_inputs:
        assert opts["fs"] == 100.0 and "fs" in inspect.signature(spec.select).parameters


def test_the_config_schema_blocks_are_the_specs():
    schema = cfgs.load_schema(SCHEMA_FILE)
    block = schema["properties"]["methods"]
    assert block["additionalProperties"] is False and list(block["properties"]) == list(SPECS)
    assert schema["properties"]["synthesis"]["properties"]["methods"]["items"]["enum"] == list(SPECS)
    raw = yaml.safe_load(SCHEMA_FILE.read_text())["properties"]["methods"]
    assert "properties" not in raw  # never hand-kept in the file
    conf = study_config("test.yaml")
    conf["methods"] = {"dppla_nested": {"tol": 1e-6}}
    cfgs.validate(conf, schema)  # every registered method runs, with its defaults
    assert conf["methods"] == {**{m: s.defaults() for m, s in SPECS.items()},
                               "dppla_nested": {**SPECS["dppla_nested"].defaults(), "tol": 1e-6}}
    for bad, match in (({"dppla_windw": {}}, "dppla_windw"),
                       ({"dppla_window": {"w": 0.5}}, "methods.dppla_window.w"),
                       ({"uniform": {"w": 2.0}}, "methods.uniform")):
        conf["methods"] = bad
        with pytest.raises(InputError, match=match):
            cfgs.validate(conf, schema)


@pytest.mark.parametrize("config", ["config.yaml", "test.yaml"])
def test_the_shipped_configs_set_only_spec_options(config):
    conf = study_config(config)
    cfgs.validate(conf, cfgs.load_schema(SCHEMA_FILE))
    for name, options in conf["methods"].items():
        assert SPECS[name].check(options) == options


def test_the_docs_methods_table_is_generated_from_the_specs():
    table = readme.methods_table()
    for name, spec in SPECS.items():
        assert f"| `{name}` | {spec.role} |" in table and spec.summary in table


def test_names_filter_by_role_and_scaling(monkeypatch):
    for role in ("exact", "relaxed", "baseline"):  # in registry order, each of its role
        assert methods.names(role) == [m for m in REGISTRY if SPECS[m].role == role]
    assert sorted(methods.names("exact") + methods.names("relaxed") + methods.names("baseline")) == sorted(SPECS)
    toy = dataclasses.replace(SPECS["uniform"], name="toy", scales_to_100k=False)
    monkeypatch.setitem(SPECS, "toy", toy)
    assert "toy" in methods.names() and "toy" not in methods.names(scales_to_100k=True)



def test_the_exact_method_is_named_by_its_spec(monkeypatch):
    assert SPECS[methods.exact_method()].role == "exact"
    monkeypatch.setitem(SPECS, "toy", dataclasses.replace(SPECS[methods.exact_method()], name="toy"))
    with pytest.raises(RuntimeError, match="exactly one exact method"):
        methods.exact_method()


def test_warm_up_runs_every_method_and_every_boolean_option(monkeypatch):
    calls = []
    for name, spec in list(SPECS.items()):
        def select(Xc, n_targets, _name=name, _select=spec.select, **options):
            calls.append((_name, tuple(sorted(options.items()))))
            return _select(Xc, n_targets, **options)
        monkeypatch.setitem(SPECS, name, dataclasses.replace(spec, select=select))
    methods.warm_up()
    assert {c[0] for c in calls} == set(SPECS)
    assert (methods.exact_method(), (("prune", False),)) in calls


TOY = '''"""Every k-th sample (a toy method of the registry test)."""

from dataclasses import dataclass

import numpy as np

from .base import MethodSpec, option


@dataclass(frozen=True)
class Options:
    """Options of :func:`select`.

    Attributes
    ----------
    k : int
        Keep every k-th sample, then trim evenly to the budget.
    """

    k: int = option(2, "Keep every k-th sample.", minimum=1)


def select(Xc, n_targets, *, k=Options.k):
    n = Xc.shape[0]
    pool = np.unique(np.r_[np.arange(0, n, k), n - 1])
    if len(pool) < n_targets:
        pool = np.arange(n)
    return pool[np.round(np.linspace(0, len(pool) - 1, n_targets)).astype(np.int64)]


SPEC = MethodSpec(name="every_kth", select=select, role="baseline", options=Options, scales_to_100k=False,
                  summary="every k-th sample, trimmed evenly to the budget (a toy)")
'''

PROBE = '''
import json, sys
import pandas as pd
from dppla_bench.study.reporting import bench, readme
from dppla_bench import figures, methods
from dppla_bench.study.pipeline import config
from dppla_bench.study.claims import units
res = sys.argv[1]
tables = {k: pd.read_csv(f"{res}/tables/{k}.csv") for k in ("errors", "correlations")}
fig, axes = figures.fig_methods(tables["errors"], units(tables["correlations"]))
labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
runs = bench.plan({"sizes": [300], "large_sizes": [3000], "rates": [0.5], "dims": [3], "repeats": 1})
print(json.dumps({"file": methods.__file__, "legend": labels, "table": readme.methods_table(),
                  "schema": list(config.load_schema("workflow/schemas/config.schema.yaml")
                                 ["properties"]["methods"]["properties"]),
                  "bench": sorted({(r.n, r.label) for r in runs})}))
'''


@pytest.mark.slow
def test_a_toy_method_is_one_module_and_one_registry_line(tmp_path):
    """Register a toy method in a copy of the package and run the tiny study with it:
    it appears in the tables, the methods figure, the README table, the schema and
    the benchmark plan (not at large n: its spec says it does not scale)."""
    work = copy_workflow(tmp_path / "wf")
    shutil.copytree(ROOT / "src", work / "src")  # mtimes kept: numba's caches stay valid
    pkg = work / "src" / "dppla_bench" / "methods"
    (pkg / "every_kth.py").write_text(TOY)
    init = (pkg / "__init__.py").read_text()
    assert init.count('    "uniform",\n') == 1
    (pkg / "__init__.py").write_text(init.replace('    "uniform",\n', '    "uniform",\n    "every_kth",\n'))
    env = {**os.environ, "PYTHONPATH": str(work / "src")}
    # the configs unchanged (every registered method runs); only the stages that compare methods
    run_snakemake(work, "--printshellcmds", "results/tables/correlations.csv",
                  "results/figures/methods_comparison.png", env=env)
    corr = pd.read_csv(work / "results" / "tables" / "correlations.csv")
    assert set(corr["method"]) == set(SPECS) | {"every_kth"}
    toy = corr[corr["method"] == "every_kth"]
    assert len(toy) == len(corr) / (len(SPECS) + 1) and toy["pearson"].notna().any()
    err = pd.read_csv(work / "results" / "tables" / "errors.csv")
    assert (err[err["method"] == "every_kth"]["error_ratio"] >= 1 - 1e-9).all()
    out = subprocess.run([sys.executable, "-c", PROBE, str(work / "results")], cwd=work, env=env,
                         capture_output=True, text=True, check=True)
    probe = json.loads(out.stdout)
    assert probe["file"].startswith(str(work))  # the copy's package was the one run
    assert "every_kth" in probe["legend"] and "| `every_kth` | baseline | `k=2` |" in probe["table"]
    assert probe["schema"][-1] == "every_kth"
    assert [300, "every_kth"] in probe["bench"] and [3000, "every_kth"] not in probe["bench"]
    assert [3000, "uniform"] in probe["bench"]


def test_kernels_cached_sees_an_empty_cache(tmp_path):
    """A fresh numba cache folder has no compiled kernels: the first run will compile."""
    import subprocess
    import sys

    code = "from dppla_bench.methods import kernels_cached; print(kernels_cached())"
    env = {**__import__("os").environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
