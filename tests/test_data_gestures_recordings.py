"""Readers on the shipped recordings (resources/mocap/README.md), gap filling, bad files."""

import numpy as np
import pytest

from dppla_bench.errors import DpplaError, GapError, RecordingError
from dppla_bench.data.gestures import load_recording, read_markers
from dppla_bench.data.gestures.bvh import bvh_forward_kinematics, parse_bvh
from dppla_bench.signals.preprocess import fill_gaps, lowpass, resample

TENNIS = dict(endpoint=["Derrick:RWRA", "Derrick:RWRB"], origin="Derrick:RSHO")


@pytest.mark.parametrize(
    "name,frames,rate,kw,dist",
    [
        ("kinematics_tennis_serve.c3d", 1092, 50.0, TENNIS, (0.18, 0.60)),
        ("markers_analogs.c3d", 580, 100.0,
         dict(endpoint=["Daphnee:STYLr", "Daphnee:STYLu"], origin="Daphnee:ACRO_tip", max_gap_s=0.2),
         (0.211, 0.568)),
        ("ABD_NL001_FP03.trc", 1589, 100.0, dict(endpoint="centusrs", origin="ac"), (0.451, 0.498)),
        ("60_09_scaled.bvh", 2575, 120.0,
         dict(endpoint="rHand", origin="rShldr", units="m", frames=(4, 2575)), (0.096, 0.390)),
        ("60_01_scaled.bvh", 2242, 120.0,
         dict(endpoint="rHand", origin="rShldr", units="m", frames=(4, 2242)), (0.140, 0.381)),
    ],
)
def test_readers_frame_count_rate_and_distance_range(data_dir, name, frames, rate, kw, dist):
    m = read_markers(data_dir / name, units=kw.get("units"))
    assert m.n_frames == frames
    assert np.isclose(m.fs, rate, rtol=1e-4)
    g = load_recording(data_dir / name, rate=m.fs, **kw)
    d = np.linalg.norm(g.X, axis=1)
    assert abs(d.min() - dist[0]) < 0.006 and abs(d.max() - dist[1]) < 0.006


def test_c3d_units_are_converted(data_dir):
    m = read_markers(data_dir / "markers_analogs.c3d")  # stored in mm
    x = m.positions["Daphnee:STYLr"][:, 0]
    assert 0.14 < np.nanmin(x) < 0.141 and 0.612 < np.nanmax(x) < 0.613


def test_bvh_forward_kinematics_matches_bvhio(data_dir):
    bvhio = pytest.importorskip("bvhio")
    path = data_dir / "dataset-1_bye_feminine_001.bvh"
    joints, motion, dt = parse_bvh(path.read_text(), str(path))
    P, _ = bvh_forward_kinematics(joints, motion)
    root = bvhio.readAsHierarchy(str(path))
    for f in (0, 57, 200, 327):
        root.loadPose(f)
        for name in ("Hand_R", "UpperArm_R", "Chest"):
            ref = np.array(root.filter(name)[0].PositionWorld)
            assert np.allclose(P[name][f], ref, atol=1e-3)  # cm


def test_body_frame_from_bvh_joint(data_dir):
    path = data_dir / "60_01_scaled.bvh"
    m = read_markers(path, units="m")
    R = m.rotations["chest"]
    # the shoulder is rigidly attached to the chest (rCollar channels are all 0):
    # constant in chest axes, at x = -0.09 (resources/mocap/README.md: the salsa notes)
    s = np.einsum("fji,fj->fi", R, m.positions["rShldr"] - m.positions["chest"])
    assert np.allclose(s, s[0], atol=1e-9) and abs(s[0, 0] + 0.09) < 0.005
    g = load_recording(path, endpoint="rHand", origin="rShldr", units="m", axes="chest",
                       frames=(4, 2242), rate=120.0)
    d = np.linalg.norm(g.X, axis=1)  # a rotation keeps the distances
    assert abs(d.min() - 0.140) < 0.006 and abs(d.max() - 0.381) < 0.006
    assert abs(g.X[:, 0].min() + 0.331) < 0.005 and abs(g.X[:, 0].max() - 0.189) < 0.005


def test_gap_filling_error_against_the_complete_twin(data_dir):
    full = read_markers(data_dir / "kinematics_tennis_serve.c3d").positions["Derrick:RSHO"]
    holed = read_markers(data_dir / "kinematics_tennis_serve_nan.c3d").positions["Derrick:RSHO"]
    missing = np.isnan(holed).any(axis=1)
    assert missing.sum() == 145
    with pytest.raises(GapError, match=r"Derrick:RSHO is missing in frames 134-147"):
        fill_gaps(holed, 50.0, max_gap_s=0.1, channel="Derrick:RSHO", source="tennis")
    filled = fill_gaps(holed, 50.0, max_gap_s=1.0)
    err = np.linalg.norm(filled[missing] - full[missing], axis=1)
    assert np.all(np.isfinite(filled))
    assert np.array_equal(filled[~missing], full[~missing])
    assert np.sqrt(np.mean(err**2)) < 0.05  # m, gaps up to 0.84 s of a tennis serve


def test_basket_sprint_is_a_clear_error_or_an_explicit_stretch(data_dir):
    path = data_dir / "kinematics_basket_sprint.c3d"
    with pytest.raises(GapError, match=r"BodyL:HandL is missing in frames 0-1621"):
        load_recording(path, endpoint="BodyL:HandL", origin="BodyL:AcromionL")
    g = load_recording(path, endpoint="BodyL:HandL", origin="BodyL:AcromionL", frames=(1622, 2069))
    assert g.X.shape == (447, 3) and np.all(np.isfinite(g.X))


def test_unknown_marker_unit_frames_and_missing_file(data_dir, tmp_path):
    path = data_dir / "ABD_NL001_FP03.trc"
    with pytest.raises(RecordingError, match="no marker or joint named 'centurs'.*centusrs"):
        load_recording(path, endpoint="centurs", origin="ac")
    with pytest.raises(RecordingError, match="unknown length unit 'furlong'"):
        read_markers(path, units="furlong")
    with pytest.raises(RecordingError, match="frames="):
        load_recording(path, endpoint="centusrs", origin="ac", frames=(10, 99999))
    with pytest.raises(RecordingError, match="file not found"):
        read_markers(tmp_path / "nothing.c3d")
    with pytest.raises(RecordingError, match="does not declare its units"):
        read_markers(data_dir / "60_01_scaled.bvh")
    with pytest.raises(RecordingError, match=r"only \d+ samples"):
        load_recording(path, endpoint="centusrs", origin="ac", frames=(0, 10))


def test_truncated_files_give_the_project_error(data_dir, tmp_path):
    for name in ("kinematics_tennis_serve.c3d", "ABD_NL001_FP03.trc", "dataset-1_bye_feminine_001.bvh"):
        raw = (data_dir / name).read_bytes()
        for frac in (0.0, 0.01, 0.5):
            p = tmp_path / f"cut_{frac}_{name}"
            p.write_bytes(raw[: int(len(raw) * frac)])
            try:
                read_markers(p, units="cm" if name.endswith(".bvh") else None)
            except DpplaError as exc:
                assert str(p) in str(exc)


def test_bvh_broken_hierarchy_and_trc_times(tmp_path, data_dir):
    text = (data_dir / "dataset-1_bye_feminine_001.bvh").read_text()
    p = tmp_path / "broken.bvh"
    p.write_text(text.replace("}", "", 3))
    with pytest.raises(RecordingError, match="broken.bvh"):
        read_markers(p, units="cm")
    lines = (data_dir / "ABD_NL001_FP03.trc").read_text().splitlines()
    lines[8], lines[9] = lines[9], lines[8]
    q = tmp_path / "times.trc"
    q.write_text("\n".join(lines))
    with pytest.raises(RecordingError, match="Time column is not increasing"):
        read_markers(q)


def test_resample_and_lowpass():
    t = np.arange(500) / 50.0
    X = np.c_[np.sin(2 * np.pi * 0.5 * t), np.cos(2 * np.pi * 0.3 * t)]
    Y = resample(X, 50.0, 120.0)
    t2 = np.arange(len(Y)) / 120.0
    assert np.allclose(Y, np.c_[np.sin(2 * np.pi * 0.5 * t2), np.cos(2 * np.pi * 0.3 * t2)], atol=1e-4)
    noise = 0.01 * np.sin(2 * np.pi * 30 * t2)[:, None]
    F = lowpass(Y + noise, 120.0)
    assert np.abs(F - Y)[50:-50].max() < 1e-3
    with pytest.raises(ValueError, match="Nyquist"):
        lowpass(Y, 15.0)


@pytest.mark.parametrize("name,kw,origin", [
    ("60_09_scaled.bvh", {"units": "m", "axes": "chest", "frames": (4, 400)}, "rShldr"),
    ("kinematics_tennis_serve.c3d", {}, "Derrick:RSHO"),
])
def test_whole_posture_keeps_every_point_and_its_name(data_dir, name, kw, origin):
    path = data_dir / name
    whole = load_recording(path, endpoint="all", origin=origin, **kw)
    names = whole.meta["names"]
    markers = read_markers(path, units=kw.get("units"))
    assert names == list(markers.positions) and whole.X.shape[1] == 3 * len(names)
    assert whole.meta["endpoint"] == "all" and len(names) >= 39  # d >= 117
    for j in (0, len(names) // 2, len(names) - 1):  # each point is the one-end-point gesture of that point
        one = load_recording(path, endpoint=names[j], origin=origin, **kw)
        np.testing.assert_allclose(whole.X[:, 3 * j:3 * j + 3], one.X, atol=1e-12)
    k = names.index(origin)
    assert np.abs(whole.X[:, 3 * k:3 * k + 3]).max() < 1e-12  # the origin relative to itself


def test_whole_posture_names_the_marker_with_a_long_gap(data_dir):
    with pytest.raises(GapError, match="Daphnee|boite"):
        load_recording(data_dir / "markers_analogs.c3d", endpoint="all", origin="Daphnee:ACRO_tip")


#: the long takes of #29 (resources/mocap/README.md, files 9-12), read as the sheet rows
#: proposed for them: the right wrist (or the hand's back) relative to the right shoulder
LONG_TAKES = [
    ("HDM_bd_05-01_01_120.c3d", 5920, 120.0,
     dict(endpoint=["Bastian:RWRA", "Bastian:RWRB"], origin="Bastian:RSHO", frames=(1190, 5790)), (0.191, 0.549)),
    ("CMU_135_02.c3d", 5202, 120.0, dict(endpoint=["male:RWRA", "male:RWRB"], origin="male:RSHO"), (0.224, 0.640)),
    ("CMU_85_12.c3d", 4499, 120.0, dict(endpoint=["Male:RWRA", "Male:RWRB"], origin="Male:RSHO"), (0.222, 0.607)),
    ("DFKI_hand_embodiment_recording.tsv", 6000, 100.0,
     dict(endpoint=["hand_top", "hand_left", "hand_right"], origin="right_shoulder"), (0.393, 0.514)),
]


@pytest.mark.parametrize("name,frames,rate,kw,dist", LONG_TAKES)
def test_long_takes_frame_count_rate_and_distance_range(data_dir, name, frames, rate, kw, dist):
    m = read_markers(data_dir / name)
    assert m.n_frames == frames and m.fs == rate
    g = load_recording(data_dir / name, rate=120.0, max_gap_s=0.0, **kw)  # no gap to fill in these points
    d = np.linalg.norm(g.X, axis=1)
    assert abs(d.min() - dist[0]) < 0.006 and abs(d.max() - dist[1]) < 0.006
    start, stop = kw.get("frames", (0, frames))
    assert abs(g.X.shape[0] - (stop - start - 1) * 120.0 / rate - 1) <= 1


def test_hdm05_stretch_leaves_out_the_t_poses_at_both_ends(data_dir):
    """Frames [1190, 5790) of the HDM05 take: before and after, the arms are held out in a
    T-pose (the wrists 1.30 m apart, still); the stretch starts and ends at the moves."""
    P = read_markers(data_dir / "HDM_bd_05-01_01_120.c3d").positions
    right = (P["Bastian:RWRA"] + P["Bastian:RWRB"]) / 2
    left = (P["Bastian:LWRA"] + P["Bastian:LWRB"]) / 2
    span = np.linalg.norm(right - left, axis=1)
    speed = np.linalg.norm(np.diff(right, axis=0), axis=1) * 120.0
    for pose in (slice(840, 1190), slice(5800, 5920)):
        assert np.all(np.abs(span[pose] - 1.305) < 0.01), pose
        assert np.median(speed[pose.start:pose.stop - 1]) < 0.1, pose
    active = slice(1190, 5790)
    assert span[active].min() < 0.3 and np.median(speed[active]) > 0.5
    assert speed[1200:1260].min() > 0.1 and span[1240] < 1.1  # already moving 10 frames in
    assert span[5780] < 1.26  # still moving into the closing T-pose 10 frames before the end
