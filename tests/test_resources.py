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
    on_disk = {p.name for p in MOCAP.iterdir() if p.suffix in (".c3d", ".trc", ".bvh")}
    assert on_disk == set(listed), "files and SHA256SUMS disagree"
    assert len(listed) == 8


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
    for text in ("Apache-2.0.txt", "GPL-3.0.txt"):
        assert (MOCAP / "LICENSES" / text).is_file()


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
