"""The documentation site (mkdocs.yml, docs/, docs/hooks.py): it builds with --strict, its
generated pages say what the code says, and the Getting started examples run."""

import importlib.util
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

import dppla_bench
from dppla_bench.compression.rate_distortion import BLENDER, SCHEMES
from dppla_bench.study.claims.plan import VERDICTS

ROOT = Path(__file__).resolve().parents[1]
NEEDED = ("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers.python")
MISSING = [m for m in NEEDED if importlib.util.find_spec(m.split(".")[0]) is None
           or importlib.util.find_spec(m) is None]
needs_mkdocs = pytest.mark.skipif(bool(MISSING), reason=f"the docs extra is not installed (no {', '.join(MISSING)}): "
                                  "pip install -e '.[docs]' (make test installs it)")


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    run = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file", str(ROOT / "mkdocs.yml"),
                          "--site-dir", str(out)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, f"mkdocs build --strict failed:\n{run.stderr[-4000:]}"
    warnings = [ln for ln in run.stderr.splitlines() if ln.startswith("WARNING")]
    assert not warnings, warnings
    return out


def _page(site, path):
    f = site / path
    assert f.is_file(), f"the site has no {path}"
    return f.read_text()


def _text(html):
    """The page's text, tags and entities stripped enough to search."""
    text = re.sub(r"<[^>]+>", "", html)
    return text.replace("&#39;", "'").replace("&quot;", '"').replace("&amp;", "&").replace("&lt;", "<") \
        .replace("&gt;", ">")


@needs_mkdocs
def test_the_site_builds_strict_with_every_page(site):
    for page in ("index.html", "getting-started.html", "method.html", "study.html", "compression-schemes.html",
                 "design.html", "summary.html", "reference/cli.html", "reference/api.html",
                 "reference/keys.html", "reference/methods.html", "reference/signals.html",
                 "reference/gestures.html", "reference/compression.html", "reference/study.html"):
        _page(site, page)
    assert "fig3_correlation_vs_rate.png" in _page(site, "index.html")
    assert (site / "fig3_correlation_vs_rate.png").is_file()
    assert not (site / "hooks.py").exists(), "the build hook must not be published"
    assert "fonts.googleapis.com" not in _page(site, "index.html"), "the site must read offline"


@needs_mkdocs
def test_the_schemes_page_lists_every_scheme_of_the_registry(site):
    text = _text(_page(site, "compression-schemes.html"))
    for name, scheme in {**SCHEMES, **BLENDER}.items():
        assert name in text, name
        assert " ".join(scheme.about.split()) in " ".join(text.split()), name
    assert f"{len(SCHEMES) + len(BLENDER)} schemes" in text


@needs_mkdocs
def test_the_cli_page_is_every_subcommands_help(site):
    text = _text(_page(site, "reference/cli.html"))
    for sub in ("targets", "reconstruct", "sheet"):
        assert f"usage: dppla-bench {sub}" in text, sub
    for option in ("--error-norm", "--curve", "--endpoint", "--no-recursive", "--c3d-frame"):
        assert option in text, option


@needs_mkdocs
def test_the_api_page_documents_every_top_level_export(site):
    html = _page(site, "reference/api.html")
    missing = [name for name in dppla_bench.__all__ if f'id="dppla_bench.{name}"' not in html]
    assert not missing, f"the API reference does not render {missing}"
    assert "Parameters" in html  # numpydoc sections rendered, not shown as text
    keys = _page(site, "reference/keys.html")
    assert 'id="dppla_bench.keys.selection.select_targets"' in keys


@needs_mkdocs
def test_the_study_page_explains_every_verdict_and_the_plan(site):
    text = _text(_page(site, "study.html"))
    for word in (*VERDICTS, "Fisher's z", "Holm", "block bootstrap", "kappa_w", "f1_target", "certified gap",
                 "statistical unit", "length check"):
        assert word in text, word
    for claim in ("velocity", "acceleration_drop", "curvature", "segmentation"):
        assert f"{claim}" in text
    assert "r >= 0.85 at every rate 0.50-0.70" in text  # the plan's reading, generated from the config
    method = _text(_page(site, "method.html"))
    for name in dppla_bench.METHODS:
        assert name in method, name


def _blocks(lang):
    text = (ROOT / "docs" / "getting-started.md").read_text()
    return [code for kind, code in re.findall(r"```(\w+)\n(.*?)```", text, re.S) if kind == lang]


def test_the_getting_started_examples_run(tmp_path, monkeypatch):
    """Every Python block of Getting started, and every `dppla-bench` line but those on a
    folder of the reader's (/data/...), on the shipped recordings."""
    from dppla_bench.cli import main

    monkeypatch.chdir(tmp_path)
    (tmp_path / "resources").symlink_to(ROOT / "resources")
    python = _blocks("python")
    assert len(python) >= 2
    namespace = {}
    for code in python:
        exec(compile(code, "docs/getting-started.md", "exec"), namespace)  # noqa: S102 (the docs' own code)
    assert (tmp_path / "keys.gltf").is_file() and (tmp_path / "recon.c3d").is_file()
    s, X = namespace["s"], namespace["X"]  # the knot-density spline: within its budget, every sample
    assert s.stored_floats <= 0.05 * X.size and s.reconstruction.shape == X.shape
    lines = [ln for code in _blocks("sh") for ln in code.splitlines()
             if ln.startswith("dppla-bench ") and "/data/" not in ln]
    assert len(lines) >= 4
    for line in lines:
        argv = shlex.split(line.split("  #")[0])[1:]
        assert main(argv) == 0, line
        out = argv[argv.index("--out") + 1]
        assert (tmp_path / out).stat().st_size > 0, line
