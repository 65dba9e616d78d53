"""Readers on mutated files: only the project's own errors, never a crash or a hang."""

import os
import time

import numpy as np
import pytest

from dppla_bench.errors import DpplaError
from dppla_bench.data.gestures import read_markers


def mutants(raw, rng, count):
    """Bit flips (mostly in the header), truncations and overwritten blocks."""
    for k in range(count):
        b = bytearray(raw)
        mode = k % 3
        if mode == 0:
            for _ in range(int(rng.integers(1, 20))):
                i = int(rng.integers(0, min(len(b), 4096) if rng.random() < 0.7 else len(b)))
                b[i] ^= 1 << int(rng.integers(0, 8))
        elif mode == 1:
            b = b[: int(rng.integers(0, len(b)))]
        else:
            i = int(rng.integers(0, len(b)))
            b[i: i + 64] = rng.integers(0, 256, 64, dtype=np.uint8).tobytes()
        yield bytes(b)


@pytest.mark.parametrize(
    "name,count", [("kinematics_tennis_serve.c3d", 24), ("ABD_NL001_FP03.trc", 150),
                   ("dataset-1_bye_feminine_001.bvh", 150), ("DFKI_hand_embodiment_recording.tsv", 45)]
)
def test_fuzzed_files_give_only_the_projects_error(data_dir, tmp_path, name, count):
    """Mutated files never hang, crash the interpreter or raise a foreign error."""
    raw = (data_dir / name).read_bytes()
    rng = np.random.default_rng(len(name))
    ext = os.path.splitext(name)[1]
    for k, blob in enumerate(mutants(raw, rng, count)):
        p = tmp_path / f"m{k}{ext}"
        p.write_bytes(blob)
        t0 = time.perf_counter()
        try:
            m = read_markers(p, units="cm" if ext == ".bvh" else None)
            assert m.n_frames >= 0
        except DpplaError as exc:
            assert str(p) in str(exc)
        assert time.perf_counter() - t0 < 30, f"mutant {k} took too long"
        p.unlink()
