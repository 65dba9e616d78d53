"""The recordings sheet: the shipped one gives the study's entries unchanged; bad sheets are
named by line, recording and column; the draft command guesses end-point and origin; the
config's cross-key checks run before any job."""


import pytest
import yaml

from conftest import DATA_DIR, ROOT, study_config
from dppla_bench.errors import InputError
from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline import sheet, stages
from test_cli import cli

SCHEMA = cfgs.load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")
#: the study and reader columns (role, compress, skeleton and reason left out: their defaults)
HEADER = "\t".join(c for c in sheet.COLUMNS if c not in sheet.DEFAULTS and c != "reason")
GOOD = "shoulder_abduction\tABD_NL001_FP03.trc\tcentusrs\tac\t\t\t\t\t100\t1589\tNL001\tGPL-3.0"


def validated(name="config.yaml", **changes):
    conf = study_config(name)
    conf.update(changes)
    cfgs.validate(conf, SCHEMA)
    return conf


def parse(*lines, header=HEADER):
    return sheet.parse_sheet("\n".join([header, *lines]) + "\n", "s.tsv")


def test_the_shipped_sheet_gives_the_entries_of_the_config_list_before_it():
    """config/recordings.tsv replaced the config's recordings list: the study receives the
    same entries, so its tables stay byte-identical."""
    conf = validated()
    before = yaml.safe_load((ROOT / "tests" / "data" / "recordings_before.yaml").read_text())["recordings"]
    listed = validated(recordings_sheet=None, recordings=before)
    assert cfgs.recordings(conf)[:len(before)] == listed["recordings"]  # then the four long ones
    shipped = stages.entries(listed)
    assert {g: e for g, e in stages.entries(conf).items() if g in shipped} == shipped
    assert [e["name"] for e in cfgs.recordings(validated("test.yaml"))] == ["shoulder_abduction"]


def test_the_shipped_sheet_rates_and_frames_are_the_files():
    from dppla_bench.data.gestures import read_markers

    for row in sheet.read_sheet(ROOT / "config" / "recordings.tsv"):
        m = read_markers(DATA_DIR / row["file"], units=row["units"])
        assert row["frames"] == m.n_frames, row["name"]
        assert row["rate"] == pytest.approx(m.fs, rel=1e-3), row["name"]
        assert row["subject"] and row["licence"], row["name"]


def test_cells_are_typed_lists_stretches_and_empty_cells():
    row, = parse("g1\ta.c3d\tRWRA;RWRB\tRSHO\tmm\tx;y;z\t10:200\t0.5\t120\t900\tme\tCC0")
    assert row["endpoint"] == ["RWRA", "RWRB"] and row["origin"] == "RSHO" and row["axes"] == ["x", "y", "z"]
    assert row["stretch"] == [10, 200] and row["max_gap_s"] == 0.5 and row["frames"] == 900 and row["line"] == 2
    assert sheet.entry(row) == {"name": "g1", "file": "a.c3d", "endpoint": ["RWRA", "RWRB"], "origin": "RSHO",
                                "units": "mm", "axes": ["x", "y", "z"], "frames": [10, 200], "max_gap_s": 0.5}
    row, = parse("\tsub dir/my-file.bvh\tHand_R\tUpperArm_R", header="name\tfile\tendpoint\torigin")
    assert row["name"] == "sub_dir_my_file" and row["units"] is None and row["rate"] is None
    text = sheet.format_sheet(parse("g1\ta.c3d\tRWRA;RWRB\tRSHO\tmm\tx;y;z\t10:200\t0.5\t120\t900\tme\tCC0"))
    assert sheet.parse_sheet(text)[0]["stretch"] == [10, 200]


@pytest.mark.parametrize("lines, message", [
    ([GOOD.replace("\t100\t", "\tfast\t")], "line 2 (shoulder_abduction), column rate: 'fast' is not a number"),
    ([GOOD.replace("\tac\t\t", "\tac\tfeet\t")], "line 2 (shoulder_abduction), column units: 'feet' is not one of"),
    ([GOOD.replace("centusrs", "a;;b")], "line 2 (shoulder_abduction), column endpoint: empty name in the list"),
    ([GOOD.replace("\tac\t", "\t\t")], "line 2 (shoulder_abduction), column origin: empty, and every row needs one"),
    ([GOOD.replace("\tac\t\t\t\t", "\tac\t\t\t2069-1622\t")], "column stretch: '2069-1622' is not start:stop"),
    ([GOOD.replace("\tac\t\t\t\t", "\tac\t\t\t9:3\t")], "column stretch: '9:3' is empty"),
    ([GOOD.replace("ABD_NL001_FP03.trc", "ABD.txt")], "line 2 (shoulder_abduction), column file:"),
    ([GOOD.replace("shoulder_abduction", "shoulder-abduction")], "column name: 'shoulder-abduction' does not match"),
    (["# a comment", GOOD, GOOD], "line 4 (shoulder_abduction), column name: the name is also on line 3"),
    ([GOOD + "\textra"], "line 2: 13 cells for 12 columns"),
    ([], "no recordings"),
])
def test_a_bad_row_is_named_by_its_line_recording_and_column(lines, message):
    with pytest.raises(InputError, match=None) as exc:
        parse(*lines)
    assert message in str(exc.value) and str(exc.value).startswith("s.tsv")


def test_a_bad_header_names_the_column():
    with pytest.raises(InputError, match="line 1: unknown column 'endpiont'; did you mean 'endpoint'"):
        parse(GOOD, header=HEADER.replace("endpoint", "endpiont"))
    with pytest.raises(InputError, match="line 1: no column origin"):
        parse("g\ta.c3d\tx", header="name\tfile\tendpoint")
    with pytest.raises(InputError, match="recordings_sheet: nope.tsv not found"):
        sheet.read_sheet("nope.tsv")


def _bvh(path, joints):
    """A small BVH file: a root and a chain of joints 10 cm apart, three frames."""
    lines, n = ["HIERARCHY", "ROOT root", "{", "OFFSET 0 0 0",
                "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"], 6
    for j in joints:
        lines += [f"JOINT {j}", "{", "OFFSET 0 10 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
        n += 3
    lines += ["End Site", "{", "OFFSET 0 5 0", "}"] + ["}"] * (len(joints) + 1)
    lines += ["MOTION", "Frames: 3", "Frame Time: 0.01"] + [" ".join(["0"] * n)] * 3
    path.write_text("\n".join(lines) + "\n")


#: what the draft guesses for the four long takes (#29): the wrist pair and the shoulder of
#: the C3D files; for the QTM export the hand's right-hand marker (the study may read the
#: midpoint of the three hand markers) and the shoulder
DRAFTED = {
    "HDM_bd_05-01_01_120.c3d": (["Bastian:RWRA", "Bastian:RWRB"], "Bastian:RSHO", 120.0, 5920),
    "CMU_135_02.c3d": (["male:RWRA", "male:RWRB"], "male:RSHO", 120.0, 5202),
    "CMU_85_12.c3d": (["Male:RWRA", "Male:RWRB"], "Male:RSHO", 120.0, 4499),
    "DFKI_hand_embodiment_recording.tsv": ("hand_right", "right_shoulder", 100.0, 6000),
}


def test_the_draft_guesses_the_shipped_recordings_and_lists_the_rest(tmp_path):
    shipped = {r["file"]: r for r in sheet.read_sheet(ROOT / "config" / "recordings.tsv")}
    d = sheet.draft(DATA_DIR)
    recordings = sorted(p.name for p in DATA_DIR.iterdir() if p.suffix in sheet.SUFFIXES)
    assert not d.unguessed and [r["file"] for r in d.rows] == recordings
    for row in d.rows:
        if row["file"] in DRAFTED:  # the long takes of #29, whatever the study's sheet reads of them
            assert (row["endpoint"], row["origin"], row["rate"], row["frames"]) == DRAFTED[row["file"]], row["file"]
            continue
        want = shipped[row["file"]]
        if row["file"] == "ABD_NL001_FP03.trc":  # the ISB styloids, whose midpoint the file's centusrs is
            assert row["endpoint"] == ["rs", "us"] and row["origin"] == want["origin"]
        else:
            assert (row["endpoint"], row["origin"]) == (want["endpoint"], want["origin"]), row["file"]
        assert row["units"] == want["units"] and row["frames"] == want["frames"], row["file"]
    notes = " ".join(n for ns in d.notes.values() for n in ns)
    assert "gaps of up to 1622 frames" in notes  # basket_sprint: the hand is hidden until frame 1622
    folder = tmp_path / "mine"
    (folder / "sub").mkdir(parents=True)
    _bvh(folder / "sub" / "arm.bvh", ["RightShoulder", "RightArm", "RightForeArm", "RightHand"])
    _bvh(folder / "odd.bvh", ["j1", "j2"])
    (folder / "broken.c3d").write_bytes(b"not a c3d")
    d = sheet.draft(folder)
    rows = {r["file"]: r for r in d.rows}
    assert (rows["sub/arm.bvh"]["endpoint"], rows["sub/arm.bvh"]["origin"]) == ("RightHand", "RightArm")
    assert rows["sub/arm.bvh"]["units"] == "cm" and rows["sub/arm.bvh"]["rate"] == 100.0
    assert "no endpoint and no origin among root, j1, j2" in d.unguessed["odd.bvh"]
    assert d.unguessed["broken.c3d"].startswith("not readable")
    proc = cli("sheet", folder, "--out", tmp_path / "draft.tsv")
    assert proc.returncode == 0, proc.stderr
    assert "not guessed: odd.bvh" in proc.stderr and "not guessed: broken.c3d" in proc.stderr
    text = (tmp_path / "draft.tsv").read_text()
    assert "# not guessed: odd.bvh" in text
    with pytest.raises(InputError, match="line .* \\(odd\\), column endpoint: empty"):
        sheet.parse_sheet(text, "draft.tsv")
    proc = cli("sheet", tmp_path / "nothing")
    assert proc.returncode == 2 and "no such folder" in proc.stderr


@pytest.mark.parametrize("changes, message", [
    ({"filter": {"cutoff_hz": 60.0, "order": 4}},
     "filter.cutoff_hz=60 must be below half of fs=120 (the Nyquist frequency, 60 Hz)"),
    ({"fs": 15.0}, "filter.cutoff_hz=10 must be below half of fs=15"),
    ({"rates": [0.5, 0.8, 0.996], "synthesis": {"rates": [0.8]}},
     "rates: 0.996 leaves 2 targets, round((1 - rate) n), for the shortest gesture, reach (600 samples at "
     "fs=120 Hz: synthetic[0].n_samples); at least 3 are needed: rates up to 0.995 only"),
    ({"bootstrap": {"n_resamples": 50, "block": 30, "level": 0.95}},
     "bootstrap.block=30 targets must be fewer than the 30 targets of the shortest gesture, reach"),
    ({"bootstrap": {"n_resamples": 50, "block_s": 5.0, "level": 0.95}},
     "bootstrap.block_s=5 must be shorter than the shortest gesture, reach (600 samples at fs=120 Hz: "
     "synthetic[0].n_samples), 5 s"),
    ({"data_dir": "/nowhere"}, "config/test_recordings.tsv, line 3 (shoulder_abduction), column file: "
                               "/nowhere/ABD_NL001_FP03.trc not found"),
])
def test_cross_key_checks_name_the_keys(changes, message, monkeypatch):
    monkeypatch.chdir(ROOT)
    conf = study_config("test.yaml")
    conf.update({k: v for k, v in changes.items() if k != "bootstrap"})
    cfgs.validate(conf, SCHEMA)
    conf.update(changes)  # bootstrap.block_s: the block in seconds, a key the schema may not have yet
    with pytest.raises(InputError) as exc:
        cfgs.check_study(conf)
    assert message in str(exc.value)


def test_the_shortest_gesture_is_known_from_the_sheet(monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT)
    lengths = dict((n, k) for n, k, _ in cfgs.gesture_lengths(validated()))
    assert lengths["basket_sprint"] == 447 and lengths["shoulder_abduction"] == 1906  # its stretch; 100 -> 120 Hz
    path = tmp_path / "s.tsv"
    path.write_text(HEADER + "\n" + GOOD.replace("\tac\t\t\t\t", "\tac\t\t\t0:2000\t") + "\n")
    with pytest.raises(InputError, match="line 2 \\(shoulder_abduction\\), column stretch: 0:2000 ends after "
                                         "the file's 1589 frames"):
        cfgs.check_study(validated("test.yaml", recordings_sheet=str(path)))
    listed = [{"name": "shoulder_abduction", "file": "ABD_NL001_FP03.trc", "endpoint": "a", "origin": "b"}]
    with pytest.raises(InputError, match="recordings\\[0\\] \\(shoulder_abduction\\): the name is also on "
                                         "config/test_recordings.tsv, line 3"):
        cfgs.check_study(validated("test.yaml", recordings=listed))


def test_the_draft_reads_qtm_exports_and_names_a_tsv_that_is_not_one(tmp_path):
    """A .tsv in the folder is read as a Qualisys export (#29): drafted with its names, rate
    and frames; another TSV (a sheet saved beside the recordings) is listed as not readable."""
    folder = tmp_path / "qtm"
    folder.mkdir()
    (folder / "reach.tsv").write_bytes((DATA_DIR / "DFKI_hand_embodiment_recording.tsv").read_bytes())
    (folder / "sheet.tsv").write_text(HEADER + "\n" + GOOD + "\n")
    d = sheet.draft(folder)
    (row,) = d.rows
    assert (row["name"], row["file"], row["rate"], row["frames"]) == ("reach", "reach.tsv", 100.0, 6000)
    assert (row["endpoint"], row["origin"], row["units"]) == ("hand_right", "right_shoulder", None)
    assert d.unguessed["sheet.tsv"].startswith("not readable: ")
    assert "not a Qualisys (QTM) TSV export" in d.unguessed["sheet.tsv"]
    assert not d.notes.get("reach.tsv")  # no gap in the hand or the shoulder
