"""The sensitivity's in-process pipeline: a value equal to the study's config gives the
study's own primary numbers (the same stages, the same params)."""

import numpy as np
import pandas as pd
import pytest

from conftest import DATA_DIR, ROOT, study_config
from dppla_bench.errors import InputError
from dppla_bench.study.analyses.sensitivity import one_method, primary_of
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.stages import STAGES, entries, run_gesture

SCHEMA = cfgs.load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")


def _tiny_config():
    conf = study_config("test.yaml")
    conf["data_dir"] = str(DATA_DIR)
    conf["recordings_sheet"] = str(ROOT / conf["recordings_sheet"])
    conf = cfgs.coerce(conf, SCHEMA)
    cfgs.validate(conf, SCHEMA)
    return cfgs.complete(conf)  # the plan's roles from the sheet, as the workflow's runs have them


def test_a_value_equal_to_the_study_config_gives_the_study_primary_numbers(tiny_run):
    conf = _tiny_config()
    study = pd.read_csv(tiny_run / "results" / "tables" / "primary.csv")
    again = primary_of(conf, n_resamples=conf["bootstrap"]["n_resamples"])
    assert list(again["claim"]) == list(study["claim"])
    for col in ("value", "corrected_low", "corrected_high", "p_adjusted", "n_units"):
        # the study judges the per-gesture tables as written (10 significant digits, pipeline.tables.write_csv),
        # the in-process run their full values: equal to what those digits carry through the pooling
        np.testing.assert_allclose(again[col].to_numpy(float), study[col].to_numpy(float), rtol=1e-7, atol=1e-9,
                                   err_msg=col, equal_nan=True)
    assert list(again["verdict"]) == list(study["verdict"])


def test_the_in_process_stages_give_the_workflow_tables(tiny_run):
    conf = _tiny_config()
    gid = next(iter(entries(conf)))
    done = run_gesture(conf, gid, upto="analysis")
    assert set(done) == {"gesture", "kinematics", "targets", "analysis"}
    for name, table in done["analysis"].items():
        path = tiny_run / "results" / STAGES["analysis"].outputs[name].format(gesture=gid)
        written = pd.read_csv(path)
        # the timings are measured, not computed
        keep = [c for c in written.columns if not c.endswith("seconds") and c != "seconds"]
        if name == "timings":
            continue
        # the tables are written with 10 significant digits (study.pipeline.tables.write_csv)
        pd.testing.assert_frame_equal(table.reset_index(drop=True)[keep], written[keep], check_dtype=False,
                                      rtol=1e-9, atol=1e-12)


def test_run_gesture_runs_only_what_the_named_stage_reads_and_caches_it():
    conf = _tiny_config()
    gid = next(g for g, e in entries(conf).items() if e["type"] == "synthetic")
    cache = {}
    done = run_gesture(one_method(conf, "uniform"), gid, upto="kinematics", cache=cache)
    assert set(done) == {"gesture", "kinematics"} and len(cache) == 2
    again = run_gesture(one_method(conf, "uniform"), gid, upto="targets", cache=cache)
    assert again["gesture"] is done["gesture"] and len(cache) == 3


def test_run_gesture_names_an_unknown_stage_or_gesture():
    conf = _tiny_config()
    with pytest.raises(InputError, match="unknown stage 'nope'"):
        run_gesture(conf, next(iter(entries(conf))), upto="nope")
    with pytest.raises(InputError, match="unknown gesture 'nope'"):
        run_gesture(conf, "nope")
