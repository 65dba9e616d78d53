"""Interop with kineticstoolkit and pyomeca (issue #31): the real packages, both ways.

Round trips (ours -> theirs -> ours) keep names, rate and values exactly; the shipped
recordings read by each library's own reader agree with ours; bad inputs are refused
with one-line InputErrors. The packages come with the ``interop`` extra (make install).
"""

import sys

import numpy as np
import pyomeca
import pytest
import xarray as xr

import dppla_bench as db
from conftest import ROOT
from dppla_bench.data import as_array, as_gesture, from_kineticstoolkit, from_pyomeca, to_kineticstoolkit, to_pyomeca
from dppla_bench.data.gestures.markers import Markers
from dppla_bench.data.interop import offline_import

from dppla_bench.errors import InputError

ktk = offline_import("kineticstoolkit")  # no network: its online version check skipped

MOCAP = ROOT / "resources" / "mocap"
TRC = MOCAP / "ABD_NL001_FP03.trc"  # 24 markers, 100 Hz, metres
C3D = MOCAP / "CMU_85_12.c3d"  # 41 markers, 120 Hz, millimetres


@pytest.fixture(scope="module")
def trc_markers():
    return db.read_markers(TRC)


@pytest.fixture(scope="module")
def c3d_markers():
    return db.read_markers(C3D)


def _same_markers(a, b):
    assert list(a.positions) == list(b.positions)
    assert a.fs == b.fs
    for name in a.positions:
        np.testing.assert_array_equal(a.positions[name], b.positions[name], err_msg=name)


def _synthetic(fs, n=257, p=3, seed=0):
    rng = np.random.default_rng(seed)
    pos = {f"m{j}": rng.normal(size=(n, 3)) for j in range(p)}
    pos["m1"][10:14] = np.nan  # a gap
    return Markers(pos, fs, "synthetic")


def _refused(fn, *args, match=None, **kwargs):
    """The call raises a one-line InputError (matching ``match``)."""
    with pytest.raises(InputError, match=match) as info:
        fn(*args, **kwargs)
    assert "\n" not in str(info.value), str(info.value)
    return str(info.value)


# --- round trips: ours -> theirs -> ours, exactly ----------------------------------------

@pytest.mark.parametrize("fs", [100.0, 120.0, 59.94, 120000 / 1001, 1 / 3, 2000.0, 148.5])
@pytest.mark.parametrize("lib", ["kineticstoolkit", "pyomeca"])
def test_markers_round_trip_exactly(fs, lib):
    m = _synthetic(fs)
    back = from_kineticstoolkit(to_kineticstoolkit(m)) if lib == "kineticstoolkit" else from_pyomeca(to_pyomeca(m))
    _same_markers(m, back)


def test_the_recording_round_trips_through_both(trc_markers):
    ts = to_kineticstoolkit(trc_markers)
    assert isinstance(ts, ktk.TimeSeries)
    assert ts.get_sample_rate() == pytest.approx(100.0)
    assert all(ts.info[n]["Unit"] == "m" for n in trc_markers.positions)
    assert all(v.shape == (trc_markers.n_frames, 4) and np.all(v[:, 3] == 1) for v in ts.data.values())
    _same_markers(trc_markers, from_kineticstoolkit(ts))
    pm = to_pyomeca(trc_markers)
    assert pm.dims == ("axis", "channel", "time") and pm.attrs == {"units": "m", "rate": 100.0}
    assert list(pm.coords["axis"].values) == ["x", "y", "z", "ones"]
    _same_markers(trc_markers, from_pyomeca(pm))


def test_a_whole_posture_gesture_round_trips():
    g = db.load_recording(TRC, endpoint="all", origin="ac")
    for out in (to_kineticstoolkit(g), to_pyomeca(g)):
        back = as_gesture(out)
        np.testing.assert_array_equal(back.X, g.X)
        assert back.fs == g.fs == 120.0 and back.meta["names"] == g.meta["names"]
        assert back.meta["units"] == "m"


def test_a_reconstruction_and_its_keys_go_out():
    g = db.load_recording(TRC, endpoint="all", origin="ac")
    names = g.meta["names"]
    X = g.X[:240]
    targets = np.array([0, 17, 60, 61, 150, 239])  # irregular, as keys are
    Y, keys = db.reconstruct(X, targets, "linear", fs=g.fs, return_keys=True)
    ts = to_kineticstoolkit(Y, names, fs=g.fs)
    np.testing.assert_array_equal(as_array(ts), Y)
    np.testing.assert_array_equal(as_array(to_pyomeca(Y, names, fs=g.fs)), Y)
    # the keys at their times: as Keys, or as the array with times=
    for kts in (to_kineticstoolkit(keys, names), to_kineticstoolkit(X[targets], names, times=targets / g.fs)):
        np.testing.assert_array_equal(kts.time, targets / g.fs)
        np.testing.assert_array_equal(kts.data[names[4]][:, :3], X[targets, 12:15])
    kp = to_pyomeca(keys, names)
    np.testing.assert_array_equal(kp.coords["time"].values, targets / g.fs)
    assert "rate" not in kp.attrs  # not uniformly sampled: no rate, so not taken back as Markers
    _refused(from_pyomeca, kp, match="attrs\\['rate'\\] missing")
    _refused(from_kineticstoolkit, to_kineticstoolkit(keys, names), match="not uniformly sampled")


# --- the shipped recordings through each library's own reader -----------------------------

def test_pyomeca_reads_the_trc_as_we_do(trc_markers):
    # pyomeca's TRC reader needs the tab separator and the trailing tab's column dropped
    pm = pyomeca.Markers.from_trc(TRC, pandas_kwargs={"sep": "\t"}, trailing_columns=1)
    assert pm.attrs["rate"] == 100.0 and "units" not in pm.attrs
    _refused(from_pyomeca, pm, match="declares no unit; pass units=")
    _same_markers(trc_markers, from_pyomeca(pm, units="m"))
    # and back: our array is pyomeca's, the ones row included
    again = to_pyomeca(from_pyomeca(pm, units="m"))
    np.testing.assert_array_equal(again.values, pm.values)
    assert list(again.coords["channel"].values) == list(pm.coords["channel"].values)


def test_pyomeca_reads_the_c3d_as_we_do(c3d_markers):
    pm = pyomeca.Markers.from_c3d(C3D)
    assert pm.attrs["units"] == "mm" and pm.attrs["rate"] == 120.0
    ours = from_pyomeca(pm)  # millimetres -> metres from attrs["units"]
    _same_markers(c3d_markers, ours)
    out = to_pyomeca(ours)
    np.testing.assert_array_equal(out.values[:3], pm.values[:3] * 1e-3)
    assert out.attrs["rate"] == pm.attrs["rate"] and out.attrs["units"] == "m"


def test_kineticstoolkit_reads_the_c3d_as_we_do(c3d_markers):
    points = ktk.read_c3d(str(C3D), convert_point_unit=True)["Points"]
    ours = from_kineticstoolkit(points)
    assert list(ours.positions) == list(c3d_markers.positions) and ours.fs == c3d_markers.fs == 120.0
    for name in ours.positions:
        np.testing.assert_allclose(ours.positions[name], c3d_markers.positions[name], rtol=1e-12, atol=1e-15)
    back = to_kineticstoolkit(ours)
    np.testing.assert_array_equal(back.time, points.time)
    assert list(back.data) == list(points.data)
    for name in points.data:
        np.testing.assert_array_equal(back.data[name], points.data[name])


def test_the_api_takes_their_objects(c3d_markers):
    """``as_array`` between a library's object and the key selection."""
    points = ktk.read_c3d(str(C3D), convert_point_unit=True)["Points"]
    name = next(n for n, P in c3d_markers.positions.items() if np.all(np.isfinite(P[:300])))
    X = as_array(points, [name])[:300]
    np.testing.assert_allclose(X, c3d_markers.positions[name][:300], rtol=1e-12)
    targets = db.select_targets(X, 8, fs=from_kineticstoolkit(points, name).fs)
    assert len(targets) == 8 and targets[0] == 0 and targets[-1] == 299
    pm = pyomeca.Markers.from_c3d(C3D)
    np.testing.assert_array_equal(as_array(pm, [name])[:300], c3d_markers.positions[name][:300])
    last = list(c3d_markers.positions)[-1]
    g = as_gesture(pm, [last, name])
    assert g.X.shape == (c3d_markers.n_frames, 6) and g.fs == 120.0 and g.meta["names"] == [last, name]
    plain = np.arange(6.0).reshape(3, 2)
    np.testing.assert_array_equal(as_array(plain), plain)
    assert as_array(g) is g.X and as_gesture(g) is g


# --- bad inputs: one-line InputErrors --------------------------------------------------

def _ts(n=5, shape=(4,), w=1.0, time=None, unit="m"):
    data = np.zeros((n, *shape))
    if shape == (4,):
        data[:, 3] = w
    info = {"Time": {"Unit": "s"}, "p": {"Unit": unit}} if unit else {"Time": {"Unit": "s"}}
    return ktk.TimeSeries(time=np.arange(n) / 10 if time is None else time, data={"p": data}, info=info)


def test_bad_timeseries_are_refused():
    _refused(from_kineticstoolkit, {"time": [0, 1]}, match="takes a kineticstoolkit TimeSeries, not dict")
    _refused(from_kineticstoolkit, _ts(shape=(3,)), match="'p' of shape \\(5, 3\\) is not an \\(5, 4\\) point series")
    _refused(from_kineticstoolkit, _ts(shape=()), match="not an \\(5, 4\\) point series")
    _refused(from_kineticstoolkit, _ts(w=0.0), match="not a point series")
    _refused(from_kineticstoolkit, _ts(time=np.array([0, 0.1, 0.2, 0.5, 0.6])), match="not uniformly sampled")
    _refused(from_kineticstoolkit, _ts(time=np.array([0, 0.1, 0.1, 0.2, 0.3])), match="not finite and increasing")
    _refused(from_kineticstoolkit, _ts(n=1), match="at least 2")
    _refused(from_kineticstoolkit, _ts(unit=None), match="declares no unit; pass units=")
    _refused(from_kineticstoolkit, _ts(unit="furlong"), match="unknown length unit")
    _refused(from_kineticstoolkit, _ts(), ["q"], match="no point named 'q'")
    assert from_kineticstoolkit(_ts(unit=None), units="mm").fs == 10.0
    ts = _ts()
    ts.data["p"][:, :3] = 1.5
    assert np.all(from_kineticstoolkit(ts, units="mm").positions["p"] == 1.5e-3)  # units= overrides "m"


def _da(values=None, dims=("axis", "channel", "time"), attrs=None, time=None, channels=("a", "b")):
    values = np.ones((4, 2, 5)) if values is None else values
    coords = {"time": np.arange(values.shape[-1]) / 10 if time is None else time}
    if channels is not None:
        coords["channel"] = list(channels)
    attrs = {"rate": 10.0, "units": "m"} if attrs is None else attrs
    return xr.DataArray(values, dims=dims, coords=coords if dims[1:] == ("channel", "time") else {}, attrs=attrs)


def test_bad_pyomeca_arrays_are_refused():
    _refused(from_pyomeca, np.zeros((4, 2, 5)), match="takes a pyomeca Markers xarray.DataArray, not ndarray")
    _refused(from_pyomeca, _da(attrs={"units": "m"}), match="no sampling rate")
    _refused(from_pyomeca, _da(attrs={"rate": "fast", "units": "m"}), match="not a number")
    _refused(from_pyomeca, _da(attrs={"rate": -1, "units": "m"}), match="not a positive number")
    _refused(from_pyomeca, _da(attrs={"rate": 12.0, "units": "m"}), match="disagrees with the time coordinate")
    _refused(from_pyomeca, _da(attrs={"rate": 10.0}), match="declares no unit")
    _refused(from_pyomeca, _da(dims=("a", "b", "c")), match="dims \\('a', 'b', 'c'\\)")
    _refused(from_pyomeca, _da(values=np.ones((2, 2, 5))), match="2 axis rows")
    _refused(from_pyomeca, _da(channels=None), match="no names")
    _refused(from_pyomeca, _da(channels=("a", "a")), match="names repeated: a")
    bad = _da()
    bad.values[3, 0, 2] = 0.0
    _refused(from_pyomeca, bad, match="not a point series")
    # a transposed array is read by its dims' names; three axis rows need no ones row
    m = from_pyomeca(_da().transpose("time", "channel", "axis"))
    assert list(m.positions) == ["a", "b"] and m.fs == 10.0
    assert from_pyomeca(_da(values=np.ones((3, 2, 5)))).positions["b"].shape == (5, 3)


def test_bad_outputs_are_refused(trc_markers):
    X = np.zeros((10, 6))
    for fn in (to_kineticstoolkit, to_pyomeca):
        _refused(fn, X, match="pass names=")
        _refused(fn, X, ["a"], fs=10, match="shape \\(10, 6\\) is not \\(n, 3 x 1 names\\)")
        _refused(fn, X[0], ["a", "b"], fs=10, match="shape \\(6,\\)")
        _refused(fn, X, ["a", "b"], match="exactly one of fs= \\(Hz\\) and times=")
        _refused(fn, X, ["a", "b"], fs=10, times=np.arange(10), match="exactly one")
        _refused(fn, X, ["a", "b"], fs=0, match="not a positive number")
        _refused(fn, X, ["a", "b"], times=np.arange(9), match="times of shape \\(9,\\) for 10 samples")
        _refused(fn, X, ["a", "b"], times=np.zeros(10), match="not finite and increasing")
        _refused(fn, X, ["a", "a"], fs=10, match="names repeated: a")
        _refused(fn, X, "ab", fs=10, match="not the string 'ab'")
        _refused(fn, trc_markers, fs=10, match="Markers carry their rate")
        _refused(fn, trc_markers, ["nope"], match="no point named 'nope'")
        _refused(fn, db.load_recording(TRC, endpoint="centusrs", origin="ac"), match="no meta\\['names'\\]")
    _refused(as_gesture, X, match="not ndarray")
    _refused(as_array, X, ["a"], match="points= and units= are for named points")
    _refused(as_array, {"x": 1}, match="a dict is not an array of numbers")
    _refused(as_array, [[1.0, 2.0], [3.0]], match="a list is not an array of numbers")


@pytest.mark.parametrize("module, fn", [("kineticstoolkit", to_kineticstoolkit), ("pyomeca", to_pyomeca)])
def test_a_missing_library_names_the_extra(monkeypatch, module, fn):
    monkeypatch.setitem(sys.modules, module, None)  # import fails as if not installed
    msg = _refused(fn, np.zeros((3, 3)), ["a"], fs=10.0, match=f"needs the {module} package")
    assert 'pip install "dppla-bench[interop]"' in msg
