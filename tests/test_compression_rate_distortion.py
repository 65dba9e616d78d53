"""The compression benchmark: the new schemes' rows, the verdicts against the peers and
Blender (evenly spaced knots count as a peer), the Markdown lines, the whole postures."""

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest
import yaml
from conftest import ROOT

import dppla_bench as db
from dppla_bench.study.analyses.compression_summary import compression_lines, compression_summary
from dppla_bench.study.pipeline.config import recordings as config_recordings
from dppla_bench.compression.rate_distortion import (
    COLUMNS,
    SCHEMES,
    WHOLE,
    rate_distortion,
)
from dppla_bench.compression.peers import uniform_lsq
from dppla_bench.compression.rate_distortion import BLENDER, Scheme, is_blender
from dppla_bench.errors import InputError
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.stages import skeleton_entries, whole_posture

from dppla_bench.study.reporting.paper.values import compression_values

SCHEMA_FILE = ROOT / "workflow" / "schemas" / "config.schema.yaml"


@pytest.fixture(scope="module")
def table():
    g = db.make_gesture("draw", n_samples=500, seed=1, noise_mm=0.5)
    schemes = ["dppla_bezier", "uniform_spline", "douglas_peucker", "dppla_density3", "dppla_density5_pc",
               "uniform_lsq3", "fitpack", "fitpack_lsq", "fitpack_channels"]
    return g.X, rate_distortion(g.X, g.fs, gesture="draw", shares=(0.05, 0.2), schemes=schemes, blender=False,
                                max_share=0.25)


def test_every_row_counts_its_floats_and_its_errors(table):
    X, df = table
    n, d = X.shape
    assert list(df.columns) == COLUMNS
    assert set(df["scheme"]) >= {"dppla_density3", "dppla_density5_pc", "uniform_lsq3", "fitpack", "fitpack_lsq"}
    assert np.allclose(df["share"], df["stored_floats"] / (n * d)) and np.all(df["share"] <= 1)
    u = df[df["scheme"] == "uniform_lsq3"]
    assert np.array_equal(u["stored_floats"], d * (u["n_keys"] + 4))  # coefficients only
    f = df[df["scheme"] == "fitpack"]
    assert np.array_equal(f["stored_floats"], f["n_keys"] + d * (f["n_keys"] + 4))  # and the knot times
    spline = df[SCHEMES_KIND(df) == "budget"]
    assert np.all(spline["share"] <= 0.2 + 1e-9)  # the budgets up to max_share only
    assert np.all(df["max_channel"] <= df["max_euclid"] + 1e-15)
    assert np.all(df["rmse"] <= df["max_euclid"] + 1e-15)  # the RMS is at most the largest error
    assert set(df.loc[df["scheme"].str.startswith("dppla"), "origin"]) == {"DPPLA"}
    assert set(df.loc[~df["scheme"].str.startswith("dppla"), "origin"]) == {"peer"}
    assert df.loc[df["scheme"].isin(["uniform_spline", "uniform_lsq3"]), "even"].all()
    assert not df.loc[df["scheme"].isin(["fitpack", "douglas_peucker", "dppla_bezier"]), "even"].any()
    a = df[df["scheme"] == "fitpack"].set_index("stored_floats")["sse"]
    b = df[df["scheme"] == "fitpack_lsq"].set_index("stored_floats")["sse"]
    assert np.all(b <= a * (1 + 1e-9))  # least squares on FITPACK's own knots


def SCHEMES_KIND(df):
    return df["scheme"].map(lambda s: SCHEMES[s].form)


def _rows(*rows):
    cols = ["gesture", "scheme", "setting", "share", "rmse", "max_euclid", "max_channel", "origin", "even"]
    return pd.DataFrame([dict(zip(cols, r)) for r in rows])


def test_summary_counts_evenly_spaced_dppla_rows_as_peers():
    rd = _rows(("g", "dppla_density5", "K=[4]", 0.10, 1.0, 3.0, 2.0, "DPPLA", False),
               ("g", "dppla_density5", "K=[1]", 0.10, 0.5, 1.5, 1.0, "DPPLA", True),  # evenly spaced: a peer
               ("g", "uniform_lsq3", "m=9", 0.10, 2.0, 4.0, 3.0, "peer", True),
               ("g", "fitpack_lsq", "nest=9", 0.05, 1.5, 2.5, 2.5, "peer", False))
    s = compression_summary(rd, shares=(0.05, 0.1))
    row = s[(s["comparison"] == "peers") & (s["share"] == 0.1)].iloc[0]
    assert row["dppla_scheme"] == "dppla_density5" and row["dppla_setting"] == "K=[4]"
    assert row["other_rmse"] == 0.5 and row["other_rmse_by"] == "dppla_density5"
    assert row["other_max_euclid_by"] == "dppla_density5" and row["rmse_ratio"] == 0.5 and not row["goal"]
    assert s[s["share"] == 0.05].empty  # no DPPLA row within 5 %
    line = compression_lines(s)[0]
    assert "in 0 of 1 cases" in line and "g at 10% (dppla_density5 K=[4])" in line and "(2.00x)" in line


def test_summary_picks_the_row_that_beats_every_peer_and_blender_by_the_margin():
    rd = _rows(("g", "dppla_bezier", "M=9", 0.05, 0.9, 5.0, 4.0, "DPPLA", False),  # least RMSE, loses max
               ("g", "dppla_density3", "K=[3]", 0.05, 1.0, 2.0, 1.0, "DPPLA", False),  # beats all three
               ("g", "douglas_peucker", "M=20", 0.05, 3.0, 4.0, 3.5, "peer", False),
               ("g", "blender_ratio", "ratio=0.99", 0.06, 20.0, 30.0, 25.0, "peer", False),
               ("g", "blender_ratio", "ratio=0.5", 0.60, 0.1, 0.2, 0.1, "peer", False))  # over max_share
    s = compression_summary(rd, shares=(0.05,))
    peers = s[s["comparison"] == "peers"].iloc[0]
    assert peers["dppla_scheme"] == "dppla_density3" and peers["goal"]
    assert peers["rmse_ratio"] == 3.0 and peers["max_euclid_ratio"] == 2.0 and peers["max_channel_ratio"] == 3.5
    blender = s[s["comparison"] != "peers"]
    assert list(blender["comparison"]) == ["blender ratio=0.99"]
    b = blender.iloc[0]
    assert b["dppla_scheme"] == "dppla_density3" and b["rmse_ratio"] == 20.0 and b["max_euclid_ratio"] == 15.0
    assert b["goal"] and b["margin"] == 10.0
    lines = compression_lines(s)
    assert "in 1 of 1 cases" in lines[0] and "at least 10x on all three in 1 of 1" in lines[1]
    assert compression_lines(s.iloc[:0]) == []


def test_whole_posture_entries_and_their_errors():
    conf = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    conf["recordings_sheet"] = str(ROOT / conf["recordings_sheet"])
    skel = skeleton_entries(conf)
    assert len(skel) >= 2 and all(e["spec"]["endpoint"] == "all" for e in skel.values())
    for name, e in skel.items():
        rec = next(r for r in config_recordings(conf) if r["name"] == name)
        assert {k: v for k, v in e["spec"].items() if k != "endpoint"} == {k: v for k, v in rec.items()
                                                                            if k != "endpoint"}
    bad = {**conf, "rate_distortion": {**conf["rate_distortion"], "skeletons": ["nowhere"]}}
    with pytest.raises(db.InputError, match="'nowhere' is not a recording"):
        skeleton_entries(bad)
    with pytest.raises(db.InputError, match="needs a recording"):
        whole_posture({"type": "synthetic", "spec": {}})
    assert WHOLE == ":all"


def test_the_config_schema_knows_every_scheme():
    block = cfgs.load_schema(SCHEMA_FILE)["properties"]["rate_distortion"]["properties"]
    for key in ("schemes", "skeleton_schemes"):
        assert block[key]["items"]["enum"] == list(SCHEMES)
    conf = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["rate_distortion"]
    assert set(conf["schemes"]) <= set(SCHEMES) and set(conf["skeleton_schemes"]) <= set(SCHEMES)
    with pytest.raises(InputError, match="rate_distortion.schemes"):
        bad = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
        bad["rate_distortion"]["schemes"] = ["no_such_scheme"]
        cfgs.validate(bad, cfgs.load_schema(SCHEMA_FILE))


def test_every_scheme_says_what_it_is_and_blender_is_known_by_name():
    for name, s in (SCHEMES | BLENDER).items():
        assert s.origin in ("DPPLA", "peer") and s.about and s.title(name), name
    assert is_blender("blender_ratio") and not is_blender("blender_like") and not is_blender("dppla_linear")
    assert all(s.needs == ("bpy",) for s in BLENDER.values())
    assert not any(s.needs for s in SCHEMES.values())


def test_a_toy_scheme_added_to_the_registry_reaches_the_schema_the_table_the_figure_and_the_paper(monkeypatch):
    """A new peer is one entry of the registry: nothing else names it."""
    import matplotlib

    matplotlib.use("Agg")
    from dppla_bench.figures import fig_rate_distortion_grid

    toy = Scheme("peer", "budget", run=lambda c, b: uniform_lsq(c.X, b, k=3), label="toy peer",
                 about="a least-squares cubic on evenly spaced knots, renamed", style=(9, "-.", "h"))
    monkeypatch.setitem(SCHEMES, "toy_peer", toy)
    enum = cfgs.load_schema(SCHEMA_FILE)["properties"]["rate_distortion"]["properties"]["schemes"]["items"]["enum"]
    assert "toy_peer" in enum
    g = db.make_gesture("reach", n_samples=300, seed=1, noise_mm=0.5)
    df = rate_distortion(g.X, g.fs, gesture="reach", shares=(0.05, 0.2), schemes=["toy_peer", "dppla_linear"],
                         blender=False, max_share=0.25)
    assert set(df["scheme"]) == {"toy_peer", "dppla_linear"} and (df.loc[df["scheme"] == "toy_peer", "origin"] == "peer").all()
    fig, axes = fig_rate_distortion_grid(df)
    labels = {t.get_text() for ax in fig.axes for leg in [ax.get_legend()] if leg for t in leg.get_texts()}
    labels |= {lab for ax in fig.axes for lab in ax.get_legend_handles_labels()[1]}
    labels |= {t.get_text() for leg in fig.legends for t in leg.get_texts()}
    assert "toy peer" in labels
    study = SimpleNamespace(table=lambda name: df if name == "rate_distortion" else None, method="dppla",
                            config={"rate_distortion": {"shares": [0.05, 0.2]}})
    values, rows = compression_values(study)
    assert "toy peer" in [r[0] for r in rows[1:]] and values["available"] == "yes"
