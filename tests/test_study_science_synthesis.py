"""The synthesis stage's table: the former columns first, then the switch counts and the
aligned joint error; tagged like the other per-gesture tables; every seed synthesised,
only the first drawn."""

import numpy as np

from conftest import DATA_DIR, ROOT, study_config
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.runs import WHICH, arm_follows
from dppla_bench.study.pipeline.stages import STAGES, entries, run_gesture
from dppla_bench.study.science.synthesis import SYNTHESIS_COLUMNS

SCHEMA = cfgs.load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")

FORMER = ["gesture", "method", "rate", "n_targets", "scale", "align_deg", "n_samples", "endpoint_rmse_full",
          "endpoint_rmse_targets", "joint_rmse_deg", "iterations_full", "iterations_targets",
          "unreachable_full", "unreachable_targets"]


def _tiny_config():
    conf = study_config("test.yaml")
    conf["data_dir"] = str(DATA_DIR)
    conf["recordings_sheet"] = str(ROOT / conf["recordings_sheet"])
    conf = cfgs.coerce(conf, SCHEMA)
    cfgs.validate(conf, SCHEMA)
    return conf


def test_the_new_columns_follow_the_former_ones():
    assert SYNTHESIS_COLUMNS[:len(FORMER)] == FORMER
    assert SYNTHESIS_COLUMNS[len(FORMER):] == ["switches_full", "switches_targets", "joint_rmse_deg_aligned",
                                               "aligned_share"]


def test_the_synthesis_table_is_tagged_like_the_other_tables():
    conf = _tiny_config()
    gid = "reach_s2-0.5mm"  # a second seed: synthesised too
    e = entries(conf)[gid]
    table, shown = run_gesture(conf, gid, upto="synthesis")["synthesis"]
    assert list(table.columns[:5]) == ["gesture", "family", "seed", "source", "name"]
    assert set(table["family"]) == {e["family"]} and set(table["seed"]) == {2}
    assert set(table["source"]) == {"synthetic"} and set(table["name"]) == {"reach"}
    assert list(table.columns[5:]) == SYNTHESIS_COLUMNS[1:]
    assert len(table) == len(conf["synthesis"]["methods"]) * len(conf["synthesis"]["rates"])
    assert (table["switches_full"] >= 0).all() and (table["switches_targets"] >= 0).all()
    assert np.isfinite(table["joint_rmse_deg_aligned"]).all()
    assert (table["joint_rmse_deg_aligned"] <= table["joint_rmse_deg"] + 1e-9).all()
    assert "X" in shown and len(shown["rates"]) == len(conf["synthesis"]["rates"])
    assert "entry" in STAGES["synthesis"].params


def test_every_seed_is_synthesised_and_the_first_drawn():
    conf = _tiny_config()
    es = entries(conf)
    synthesised = {g for g, e in es.items() if WHICH["synthesis"](e, conf)}
    drawn = {g for g, e in es.items() if WHICH["synthesis_shown"](e, conf)}
    assert {"reach_s1-0.5mm", "reach_s2-0.5mm", "shoulder_abduction"} <= synthesised
    assert drawn == {g for g, e in es.items() if arm_follows(e)}
    assert "reach_s1-0.5mm" in drawn and "reach_s2-0.5mm" not in drawn
    joints = {"type": "synthetic", "primary": False, "spec": {"kind": "joints"}}
    assert not WHICH["synthesis"](joints, conf)  # the arm follows no 9-D joint gesture
