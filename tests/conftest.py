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


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """A complete run of the tiny study (config/test.yaml) in a temporary copy."""
    from workflow_support import copy_workflow, run_snakemake

    if os.environ.get("PYTEST_XDIST_WORKER"):
        # the workers' temporary folders share a parent: the first to run the study claims it
        claim = tmp_path_factory.getbasetemp().parent / "tiny_run.worker"
        try:
            with open(claim, "x") as f:
                f.write(os.environ["PYTEST_XDIST_WORKER"])
        except FileExistsError:
            pytest.fail(f"the tiny study already ran on worker {claim.read_text()}: the xdist groups of "
                        "pytest_collection_modifyitems were not applied (pytest-xdist issue #1386?)")
    work = copy_workflow(tmp_path_factory.mktemp("wf"))
    run_snakemake(work)
    return work


def study_config(name="config.yaml"):
    """A shipped config as the workflow sees it: ``config/config.yaml``, with
    ``config/<name>`` over it (as ``--configfile config/<name>`` does)."""
    import yaml
    from snakemake.utils import update_config

    conf = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    if name != "config.yaml":
        update_config(conf, yaml.safe_load((ROOT / "config" / name).read_text()))
    return conf


#: the study's analysis plan (the claims' readings, endpoints and domain), as shipped
def _shipped_plan():
    from dppla_bench.study.pipeline.config import complete

    conf = study_config()
    conf["recordings_sheet"] = str(ROOT / conf["recordings_sheet"])
    return complete(conf)["plan"]  # the recordings' roles: the shipped sheet's


PLAN = _shipped_plan()


@pytest.hookimpl(tryfirst=True)  # before pytest-xdist reads the marks into the test ids
def pytest_collection_modifyitems(config, items):
    """Place the tests on pytest-xdist's workers (``make test`` runs ``-n auto --dist
    loadgroup``): the tests that use the tiny study's run (the session fixture
    ``tiny_run``, minutes) share one worker, so that it runs once, and go first, so that
    the other workers take the rest meanwhile; every other test stays with its module's,
    so that a module fixture runs once. Without xdist the marks do nothing.
    """
    on_tiny_run = {item for item in items if "tiny_run" in getattr(item, "fixturenames", ())}
    items.sort(key=lambda item: item not in on_tiny_run)  # stable: the order within each part is kept
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            group = "tiny_run" if item in on_tiny_run else item.nodeid.split("::")[0]
            item.add_marker(pytest.mark.xdist_group(group))
