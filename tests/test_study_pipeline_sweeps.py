"""Sweep files, their runs and the config helpers (no Snakemake run)."""


import pandas as pd
import pytest
import yaml

from conftest import ROOT, study_config
from dppla_bench.errors import InputError
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.sweeps import load_sweep, owner, summary

SCHEMA = cfgs.load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")


@pytest.fixture(scope="module")
def base():
    conf = study_config("test.yaml")
    cfgs.validate(conf, SCHEMA)  # fills defaults, as the workflow does
    conf["recordings_sheet"] = str(ROOT / conf["recordings_sheet"])  # the tests work in other folders
    conf["data_dir"] = str(ROOT / conf["data_dir"])
    return conf


def sweep(tmp_path, parameters):
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump({"description": "test", "parameters": parameters}, sort_keys=False))
    return p


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "config" / "sweeps").glob("*.yaml")))
def test_every_shipped_sweep_is_valid_and_named_like_paramspace(name, base):
    from snakemake.utils import Paramspace

    runs = load_sweep(ROOT / "config" / "sweeps" / f"{name}.yaml", SCHEMA, base)
    assert len(runs) >= 2 and len({r["path"] for r in runs}) == len(runs)  # a choice of two is a sweep too
    (key,) = runs[0]["values"]
    numeric = [r["values"][key] for r in runs if isinstance(r["values"][key], (int, float))]
    if numeric:  # Paramspace's key~value folders (it cannot take a dotted column name itself)
        space = Paramspace(pd.DataFrame({"value": numeric}), filename_params="*")
        assert [r["path"] for r in runs] == [p.replace("value~", f"{key}~") for p in space.instance_patterns]
    for r in runs:
        assert cfgs.get(r["config"], key) == r["values"][key]


def test_sweep_file_errors_name_the_problem(tmp_path, base):
    with pytest.raises(InputError, match="did you mean 'filter.cutoff_hz'"):
        load_sweep(sweep(tmp_path, {"filter.cutof_hz": [6.0]}), SCHEMA, base)
    with pytest.raises(InputError, match="filter.cutoff_hz.*no values"):
        load_sweep(sweep(tmp_path, {"filter.cutoff_hz": []}), SCHEMA, base)
    with pytest.raises(InputError, match="filter.cutoff_hz=-1.0 is rejected by the schema"):
        load_sweep(sweep(tmp_path, {"filter.cutoff_hz": [6.0, -1.0]}), SCHEMA, base)
    with pytest.raises(InputError, match="'methods' cannot be swept"):
        load_sweep(sweep(tmp_path, {"methods": {"a": {"dppla": {}}}}), SCHEMA, base)
    with pytest.raises(InputError, match="one or two"):
        load_sweep(sweep(tmp_path, {"seed": [1], "fs": [100.0], "max_gap_s": [0.1]}), SCHEMA, base)
    with pytest.raises(InputError, match="lists a value twice"):
        load_sweep(sweep(tmp_path, {"seed": [1, 1]}), SCHEMA, base)
    with pytest.raises(InputError, match="not found; shipped sweeps: .*cutoff"):
        load_sweep(ROOT / "config" / "sweeps" / "nope.yaml", SCHEMA, base)


def test_two_keys_make_a_grid_and_strings_from_the_command_line_are_typed(tmp_path, base):
    runs = load_sweep(sweep(tmp_path, {"seed": ["1", "2"], "bootstrap.block_s": [0.5, 1.0]}), SCHEMA, base)
    assert [r["path"] for r in runs] == ["seed~1/bootstrap.block_s~0.5", "seed~1/bootstrap.block_s~1.0",
                                         "seed~2/bootstrap.block_s~0.5", "seed~2/bootstrap.block_s~1.0"]
    assert runs[1]["config"]["seed"] == 1 and runs[1]["config"]["bootstrap"]["block_s"] == 1.0
    assert base["bootstrap"]["block_s"] == 1.0  # the base config is not changed


def test_coerce_reads_strings_where_the_schema_wants_numbers():
    got = cfgs.coerce({"bootstrap": {"n_resamples": "500", "level": "0.9"}, "target_curvature": "mean",
                       "data_dir": "12"}, SCHEMA)
    assert got == {"bootstrap": {"n_resamples": 500, "level": 0.9}, "target_curvature": "mean", "data_dir": "12"}
    assert cfgs.coerce({"bootstrap": {"n_resamples": "many"}}, SCHEMA)["bootstrap"]["n_resamples"] == "many"


def test_owner_shares_a_stage_between_runs_that_agree_on_it():
    runs = {"a": {"x": 1, "y": 1}, "b": {"x": 1, "y": 2}, "c": {"x": 2, "y": 2}}
    assert [owner(list(runs), r, lambda q: runs[q]["x"]) for r in runs] == ["a", "a", "c"]
    assert [owner(list(runs), r, lambda q: [runs[q]["x"], runs[q]["y"]]) for r in runs] == ["a", "b", "c"]


def test_summary_puts_the_swept_keys_first():
    t = pd.DataFrame({"gesture": ["g"], "pearson": [0.5]})
    s = summary({"r1": t, "r2": t.assign(pearson=0.7)}, {"r1": {"k": 1.0}, "r2": {"k": 2.0}})
    assert list(s.columns) == ["k", "gesture", "pearson"] and list(s["k"]) == [1.0, 2.0]


class W:  # a stand-in for Snakemake's wildcards
    def __init__(self, **kw):
        self.__dict__.update(kw)


def test_runs_share_what_a_sweep_does_not_change(tmp_path, base, monkeypatch):
    from dppla_bench.study.pipeline.runs import Runs

    monkeypatch.chdir(tmp_path)
    (tmp_path / "config" / "sweeps").mkdir(parents=True)
    sweep(tmp_path / "config" / "sweeps", {"bootstrap.block_s": [0.5, 1.0]}).rename(tmp_path / "config/sweeps/b.yaml")
    runs = Runs(dict(base, sweep="b"), SCHEMA)
    first, second = runs.configs
    assert first.endswith("bootstrap.block_s~0.5") and second.endswith("bootstrap.block_s~1.0")
    w = W(study=second, gesture="reach_s1-0.5mm")
    assert runs.output_of("targets")(w)[0] == f"{first}/targets/reach_s1-0.5mm/dppla.npz"  # shared
    assert runs.output_of("kinematics")(w) == f"{first}/kinematics/reach_s1-0.5mm.npz"
    assert runs.gesture_tables("analysis", "correlations")(w)[0].startswith(second)  # per value
    assert runs.param("bootstrap.block_s")(w) == 1.0 and runs.stage_params("analysis")["bootstrap"](w)["block_s"] == 1.0
    main = Runs(dict(base, sensitivity={"sweeps": [], "n_resamples": 0}), SCHEMA)
    assert list(main.configs) == ["results"] and main.constraints()["study"] == "results"


def test_a_param_added_to_a_stage_stops_a_sweep_sharing_its_job(tmp_path, base, monkeypatch):
    """The params a stage's rule receives are what decides sharing: adding one to the
    stage's list both passes it to the job and makes the values of a sweep over it
    run the job each."""
    import dataclasses

    from dppla_bench.study.pipeline.runs import Runs
    from dppla_bench.study.pipeline.stages import STAGES

    monkeypatch.chdir(tmp_path)
    (tmp_path / "config" / "sweeps").mkdir(parents=True)
    sweep(tmp_path / "config" / "sweeps", {"bootstrap.block_s": [0.5, 1.0]}).rename(tmp_path / "config/sweeps/b.yaml")
    w = W(study="results/sweeps/b/bootstrap.block_s~1.0", gesture="reach_s1-0.5mm")
    first = "results/sweeps/b/bootstrap.block_s~0.5"
    shared = Runs(dict(base, sweep="b"), SCHEMA)
    assert shared.output_of("targets")(w)[0].startswith(first)
    targets = STAGES["targets"]
    more = dict(STAGES, targets=dataclasses.replace(targets, params={**targets.params, "bootstrap": "bootstrap"}))
    runs = Runs(dict(base, sweep="b"), SCHEMA, stages=more)
    assert runs.stage_params("targets")["bootstrap"](w)["block_s"] == 1.0  # the job receives it
    assert runs.output_of("targets")(w)[0].startswith(w.study)  # and runs once per value
    assert runs.output_of("kinematics")(w).startswith(first)  # what does not read targets is still shared
