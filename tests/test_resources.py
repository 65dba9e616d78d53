"""The recordings shipped in resources/mocap: present, unchanged, documented."""

import hashlib

import pytest

from conftest import ROOT

MOCAP = ROOT / "resources" / "mocap"


def checksums():
    rows = [line.split() for line in (MOCAP / "SHA256SUMS").read_text().splitlines() if line.strip()]
    return {name: digest for digest, name in rows}


def test_every_recording_is_listed_with_its_checksum():
    listed = checksums()
    on_disk = {p.name for p in MOCAP.iterdir() if p.suffix in (".c3d", ".trc", ".bvh", ".tsv")}
    assert on_disk == set(listed), "files and SHA256SUMS disagree"
    assert len(listed) == 12
    # the four long takes of issue #29
    assert {"HDM_bd_05-01_01_120.c3d", "CMU_135_02.c3d", "CMU_85_12.c3d",
            "DFKI_hand_embodiment_recording.tsv"} <= set(listed)


@pytest.mark.parametrize("name", sorted(checksums()))
def test_recording_is_unchanged(name):
    digest = hashlib.sha256((MOCAP / name).read_bytes()).hexdigest()
    assert digest == checksums()[name], f"{name} is corrupted or replaced (sha256 {digest})"


def test_every_recording_has_its_source_and_licence_in_the_readme():
    readme = (MOCAP / "README.md").read_text()
    for name, digest in checksums().items():
        row = next((line for line in readme.splitlines() if f"`{name}`" in line and line.startswith("|")), None)
        assert row is not None, f"{name} has no row in resources/mocap/README.md"
        assert digest[:8] in row and digest[-6:] in row, f"{name}: README checksum differs from SHA256SUMS"
    for text in ("Apache-2.0.txt", "GPL-3.0.txt", "CC-BY-SA-3.0.txt", "BSD-3-Clause.txt", "CMU-mocap.txt"):
        assert (MOCAP / "LICENSES" / text).is_file()
        assert f"LICENSES/{text}" in readme or text in ("Apache-2.0.txt", "GPL-3.0.txt"), f"README does not name {text}"


@pytest.mark.parametrize("text, needles", [
    ("CC-BY-SA-3.0.txt", ("HDM_bd_05-01_01_120.c3d", "Attribution-ShareAlike 3.0", "CG-2007-2", "Müller")),
    ("BSD-3-Clause.txt", ("DFKI_hand_embodiment_recording.tsv", "Copyright 2021-2022 Alexander Fabisch",
                          "Neither the name of the copyright holder", "10.1109/Humanoids53995.2022.10000165")),
    ("CMU-mocap.txt", ("CMU_135_02.c3d", "CMU_85_12.c3d", "60_09_scaled.bvh",
                       "obtained from mocap.cs.cmu.edu", "NSF EIA-0196217")),
])
def test_licence_notices_name_their_files_and_attributions(text, needles):
    notice = (MOCAP / "LICENSES" / text).read_text(encoding="utf-8")
    for needle in needles:
        assert needle in notice, f"LICENSES/{text} lacks {needle!r}"


def test_recordings_are_kept_byte_for_byte_by_git():
    # the QTM export has CRLF line ends: a text conversion would break its checksum
    assert (MOCAP / ".gitattributes").read_text().split("\n")[1].strip() == "* -text"
    assert b"\r\n" in (MOCAP / "DFKI_hand_embodiment_recording.tsv").read_bytes()[:200]


def test_configs_read_the_shipped_recordings():
    import yaml

    from dppla_bench.study.pipeline import sheet

    for cfg in ("config.yaml", "test.yaml"):
        conf = yaml.safe_load((ROOT / "config" / cfg).read_text())
        assert conf["data_dir"] == "resources/mocap"
        rows = sheet.read_sheet(ROOT / conf["recordings_sheet"])
        assert rows and not conf.get("recordings")
        for rec in rows:
            assert (MOCAP / rec["file"]).is_file(), f"{cfg}: {rec['file']} is not shipped"
