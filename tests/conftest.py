import os
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA_DIR = Path(os.environ.get("DPPLA_DATA_DIR", ROOT / "resources" / "mocap"))


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture(scope="session")
def data_dir():
    if not DATA_DIR.is_dir():
        pytest.fail(f"recordings not found at {DATA_DIR} (the clone ships them in resources/mocap)")
    return DATA_DIR


def direct_error(X, targets):
    """Obvious reference of the DPPLA objective: interpolate each segment with numpy."""
    X = np.asarray(X, float)
    e = 0.0
    for a, b in zip(targets[:-1], targets[1:]):
        t = np.arange(a, b + 1)
        s = (t - a) / (b - a)
        approx = X[a] + s[:, None] * (X[b] - X[a])
        e += float(((X[a : b + 1] - approx) ** 2).sum())
    return e


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """A complete run of the tiny study (config/test.yaml) in a temporary copy."""
    from workflow_support import copy_workflow, run_snakemake

    work = copy_workflow(tmp_path_factory.mktemp("wf"))
    run_snakemake(work)
    return work
