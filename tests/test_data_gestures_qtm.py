"""The Qualisys Track Manager TSV reader (#29): the shipped DFKI export, and broken copies."""

import numpy as np
import pytest

from dppla_bench.data.gestures import load_recording, read_markers
from dppla_bench.data.gestures.qtm import read_qtm
from dppla_bench.errors import DpplaError, RecordingError

NAME = "DFKI_hand_embodiment_recording.tsv"
HAND = ["hand_top", "hand_left", "hand_right"]
NAMES = HAND + ["thumb_tip", "thumb_middle", "little_tip", "little_middle", "ring_tip", "ring_middle",
                "middle_middle", "middle_tip", "index_tip", "index_middle", "right_elbow", "back_top",
                "back_left", "back_right", "right_shoulder", "pillow_top", "pillow_left", "pillow_right"]


@pytest.fixture(scope="module")
def qtm_lines():
    """The shipped export's lines (CRLF kept apart: the copies are written back with it)."""
    from conftest import DATA_DIR

    return (DATA_DIR / NAME).read_bytes().decode("utf-8").split("\r\n")


@pytest.fixture(scope="module")
def markers():
    from conftest import DATA_DIR

    return read_markers(DATA_DIR / NAME)


def write(tmp_path, lines, name="broken.tsv", eol="\r\n"):
    p = tmp_path / name
    p.write_bytes(eol.join(lines).encode("utf-8"))
    return p


def refused(path, *words):
    """The reader's error on a broken file: a RecordingError, one line, naming the file."""
    with pytest.raises(RecordingError) as exc:
        read_markers(path)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"{path}: "), msg
    for w in words:
        assert w in msg, msg
    return msg


# -- the real file ---------------------------------------------------------------------------

def test_the_shipped_export_header_names_rate_and_frames(markers):
    assert list(markers.positions) == NAMES
    assert markers.fs == 100.0 and markers.n_frames == 6000
    assert all(p.shape == (6000, 3) for p in markers.positions.values())


def test_millimetres_become_metres(markers, data_dir):
    # the first data row: hand_top 110.406 135.075 460.584 (mm)
    np.testing.assert_allclose(markers.positions["hand_top"][0], [0.110406, 0.135075, 0.460584], atol=1e-9)
    np.testing.assert_allclose(markers.positions["pillow_right"][-1] * 1e3,
                               [float(v) for v in (data_dir / NAME).read_text().splitlines()[-1].split("\t")[-3:]])
    # the hand to the elbow: a forearm's length, 275 +- 5 mm (SOURCES.md, resources/mocap/README.md)
    d = np.linalg.norm(markers.positions["hand_top"] - markers.positions["right_elbow"], axis=1)
    assert abs(np.median(d) - 0.275) < 0.005
    # units= overrides QTM's millimetres
    cm = read_qtm(str(data_dir / NAME), "cm")
    np.testing.assert_allclose(cm.positions["hand_top"], markers.positions["hand_top"] * 10)


def test_gaps_are_nan_where_qtm_wrote_nan(markers, qtm_lines):
    gaps = {n: int(np.isnan(p).any(axis=1).sum()) for n, p in markers.positions.items()}
    assert gaps == {n: 0 for n in NAMES} | {"thumb_tip": 493, "ring_tip": 42, "middle_tip": 78}
    # a gap is all three coordinates, exactly where the file says NaN
    rows = [ln.split("\t") for ln in qtm_lines[12:] if ln]
    j = 2 + 3 * NAMES.index("thumb_tip")
    written = np.array([r[j] == "nan" for r in rows])
    assert np.array_equal(written, np.isnan(markers.positions["thumb_tip"]).all(axis=1))


def test_the_export_loads_as_a_study_gesture(data_dir):
    g = load_recording(data_dir / NAME, endpoint=HAND, origin="right_shoulder", rate=120.0)
    assert g.X.shape == (7199, 3) and g.fs == 120.0  # 59.99 s
    assert g.meta["original_rate"] == 100.0 and g.meta["endpoint"] == "+".join(HAND)
    assert g.meta["origin"] == "right_shoulder" and g.meta["units"] == "m"
    # small reaches: the hand relative to the shoulder spans about 10 x 14 x 16 cm
    span = np.ptp(g.X, axis=0)
    assert np.all((span > 0.09) & (span < 0.2)), span
    whole = load_recording(data_dir / NAME, endpoint="all", origin="right_shoulder", rate=100.0, max_gap_s=5.0)
    assert whole.meta["names"] == NAMES and whole.X.shape == (6000, 63)
    assert np.allclose(whole.X[:, 3 * NAMES.index("right_shoulder"):][:, :3], 0)


def test_an_lf_copy_and_a_missing_frame_count_read_the_same(tmp_path, qtm_lines, markers):
    lf = read_markers(write(tmp_path, qtm_lines, "lf.tsv", eol="\n"))
    assert lf.n_frames == 6000 and np.array_equal(lf.positions["hand_top"], markers.positions["hand_top"],
                                                  equal_nan=True)
    no_count = read_markers(write(tmp_path, qtm_lines[1:], "no_count.tsv"))
    assert no_count.n_frames == 6000 and list(no_count.positions) == NAMES


def test_an_older_export_without_column_header_and_zero_for_missing(tmp_path):
    """QTM before 2.x: no TRAJECTORY_TYPES, no column header line, a missing marker as 0 0 0."""
    lines = ["NO_OF_FRAMES\t3", "NO_OF_CAMERAS\t4", "NO_OF_MARKERS\t2", "FREQUENCY\t50",
             "NO_OF_ANALOG\t0", "DESCRIPTION\t--", "TIME_STAMP\t2008-01-01, 10:00", "DATA_INCLUDED\t3D",
             "MARKER_NAMES\twrist\tshoulder",
             "100.0\t0.0\t0.0\t0.000\t0.000\t0.000",
             "110.0\t0.0\t0.0\t-5.0\t0.0\t300.0",
             "120.0\t0.0\t0.0\t-5.0\t0.0\t300.0", ""]
    m = read_markers(write(tmp_path, lines, "old.tsv"))
    assert m.fs == 50.0 and m.n_frames == 3 and list(m.positions) == ["wrist", "shoulder"]
    np.testing.assert_allclose(m.positions["wrist"][:, 0], [0.1, 0.11, 0.12])
    assert np.isnan(m.positions["shoulder"][0]).all() and np.allclose(m.positions["shoulder"][2], [-0.005, 0, 0.3])
    # with Frame and Time but still no column header
    lines[9:12] = [f"{k + 1}\t{k * 0.02:.5f}\t" + ln for k, ln in enumerate(lines[9:12])]
    m2 = read_markers(write(tmp_path, lines, "old_ft.tsv"))
    np.testing.assert_array_equal(m2.positions["wrist"], m.positions["wrist"])


# -- broken copies -----------------------------------------------------------------------------

def test_a_truncated_file_is_refused(tmp_path, qtm_lines):
    # cut inside a data row: that row is short
    text = "\r\n".join(qtm_lines)
    p = tmp_path / "cut.tsv"
    p.write_bytes(text[: len(text) // 2].encode())
    refused(p, "columns, 65 expected", "truncated?")
    # cut at a line end: fewer rows than NO_OF_FRAMES
    p = write(tmp_path, qtm_lines[:12 + 2999], "cut_rows.tsv")
    refused(p, "NO_OF_FRAMES 6000", "2999 data rows", "truncated?")
    # only the header
    refused(write(tmp_path, qtm_lines[:12], "header_only.tsv"), "0 data rows")
    refused(write(tmp_path, [""], "empty.tsv"), "not a Qualisys (QTM) TSV export")


def test_a_wrong_marker_count_is_refused(tmp_path, qtm_lines):
    lines = list(qtm_lines)
    lines[2] = "NO_OF_MARKERS\t20"
    refused(write(tmp_path, lines), "NO_OF_MARKERS 20", "MARKER_NAMES has 21 names")
    # names and count agree, the columns do not
    lines = list(qtm_lines)
    lines[2], lines[9] = "NO_OF_MARKERS\t20", "\t".join(qtm_lines[9].split("\t")[:-1])
    refused(write(tmp_path, lines, "columns.tsv"), "column header line 12", "63 marker columns for 20 markers (60 expected)")
    # no column header line: the data rows are too wide
    lines = [ln for k, ln in enumerate(lines) if k not in (10, 11)]
    refused(write(tmp_path, lines, "rows.tsv"), "line 11 has 65 columns, 60 expected")


def test_no_or_a_bad_frequency_is_refused(tmp_path, qtm_lines):
    lines = [ln for ln in qtm_lines if not ln.startswith("FREQUENCY")]
    refused(write(tmp_path, lines), "no FREQUENCY line")
    for bad, words in [("FREQUENCY\tfast", ("FREQUENCY is 'fast', not one number",)),
                       ("FREQUENCY\t", ("FREQUENCY is '', not one number",)),
                       ("FREQUENCY\t0", ("FREQUENCY 0.0 is not a positive rate",)),
                       ("FREQUENCY\tnan", ("not a positive rate",)),
                       ("FREQUENCY\t50", ("Time column does not step by 1/FREQUENCY = 0.02 s", "data row 2"))]:
        lines = list(qtm_lines)
        lines[3] = bad
        refused(write(tmp_path, lines, "rate.tsv"), *words)


def test_a_non_numeric_cell_is_refused_with_its_line_and_marker(tmp_path, qtm_lines):
    lines = list(qtm_lines)
    cells = lines[12 + 99].split("\t")
    cells[2 + 3 * NAMES.index("right_elbow") + 1] = "12,5"
    lines[12 + 99] = "\t".join(cells)
    refused(write(tmp_path, lines), "line 112, marker right_elbow Y: '12,5' is not a number")
    lines = list(qtm_lines)
    lines[12] = "x" + lines[12]
    refused(write(tmp_path, lines, "first.tsv"), "line 13, Frame: 'x1' is not a number")
    lines = list(qtm_lines)
    cells = qtm_lines[20].split("\t")
    cells[1] = "0.0800x"
    lines[20] = "\t".join(cells)
    refused(write(tmp_path, lines, "time.tsv"), "line 21, Time: '0.0800x' is not a number")


def test_other_inconsistencies_are_refused(tmp_path, qtm_lines):
    cases = {
        "skipped_frame": qtm_lines[:12] + qtm_lines[13:],  # frame 2 missing: rows 5999 vs 6000
        "duplicate_name": qtm_lines[:9] + [qtm_lines[9].replace("hand_left", "hand_top")] + qtm_lines[10:],
        "six_d": qtm_lines[:8] + ["DATA_INCLUDED\t6D"] + qtm_lines[9:],
        "twice": qtm_lines[:4] + ["FREQUENCY\t100"] + qtm_lines[4:],
        "infinite": qtm_lines[:12] + [qtm_lines[12].replace("110.406", "inf")] + qtm_lines[13:],
    }
    words = {
        "skipped_frame": ("NO_OF_FRAMES 6000, the file has 5999 data rows",),
        "duplicate_name": ("MARKER_NAMES has duplicates: hand_top",),
        "six_d": ("export of '6D' data; only 3D",),
        "twice": ("FREQUENCY given twice",),
        "infinite": ("line 13: an infinite value in column 3",),
    }
    for name, lines in cases.items():
        refused(write(tmp_path, lines, f"{name}.tsv"), *words[name])
    # a row dropped with NO_OF_FRAMES corrected: the Frame column jumps
    lines = list(qtm_lines)
    lines[0] = "NO_OF_FRAMES\t5999"
    del lines[12 + 50]
    refused(write(tmp_path, lines, "gap.tsv"), "Frame column does not count up by one (at data row 51)")


def test_a_tsv_that_is_no_qtm_export_is_named(tmp_path):
    from conftest import ROOT

    sheet = ROOT / "config" / "recordings.tsv"
    p = tmp_path / "recordings.tsv"
    p.write_bytes(sheet.read_bytes())
    refused(p, "not a Qualisys (QTM) TSV export")
    with pytest.raises(DpplaError):  # the project's base error, and a ValueError
        read_markers(p)
    with pytest.raises(ValueError):
        read_markers(p)
    (tmp_path / "bad.tsv").write_bytes(b"NO_OF_FRAMES\t2\r\n\xff\xfe")
    refused(tmp_path / "bad.tsv", "cannot read QTM TSV file")


# -- the command line: one line, exit 2, no traceback -----------------------------------------

def _broken_copies(tmp_path, qtm_lines):
    text = "\r\n".join(qtm_lines)
    cut = tmp_path / "cut.tsv"
    cut.write_bytes(text[: len(text) // 2].encode())
    count = list(qtm_lines)
    count[2] = "NO_OF_MARKERS\t20"
    cell = list(qtm_lines)
    cells = cell[12 + 99].split("\t")
    cells[3] = "12,5"
    cell[12 + 99] = "\t".join(cells)
    return {"truncated": cut, "marker count": write(tmp_path, count, "count.tsv"),
            "no FREQUENCY": write(tmp_path, [ln for ln in qtm_lines if not ln.startswith("FREQUENCY")], "rate.tsv"),
            "non-numeric cell": write(tmp_path, cell, "cell.tsv")}


def test_every_broken_export_is_one_line_from_the_command_line(tmp_path, qtm_lines):
    import subprocess
    import sys

    for what, path in _broken_copies(tmp_path, qtm_lines).items():
        r = subprocess.run([sys.executable, "-m", "dppla_bench.cli", "targets", str(path), "--endpoint", "hand_right",
                            "--origin", "right_shoulder", "--rate", "0.9"], capture_output=True, text=True, timeout=300)
        errors = [ln for ln in r.stderr.splitlines() if ln.startswith("dppla-bench: error: ")]
        assert r.returncode == 2 and "Traceback" not in r.stderr, (what, r.stderr)
        assert len(errors) == 1 and str(path) in errors[0], (what, r.stderr)
