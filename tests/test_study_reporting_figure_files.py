"""The figure files' registry: the workflow's figure outputs, the report's captions and
the paper's figures all come from it; a figure added there reaches all three."""

import os
import re
import shutil
import subprocess
import sys

from conftest import ROOT
from dppla_bench.study.reporting import figure_files
from dppla_bench.study.reporting.figure_files import FIGURE_FILES, of_rule, paper_figures
from dppla_bench.study.reporting.paper import FIGURES
from workflow_support import copy_workflow, snakemake_command

import pytest


def test_every_caption_exists_and_every_caption_file_is_used():
    captions = {f.caption for f in FIGURE_FILES if f.caption is not None}
    report = ROOT / "workflow" / "report"
    assert not [c for c in captions if not (report / c).is_file()]
    # every caption file is a figure's or named by a rule's report() (the tables')
    rules = "".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))
    named = set(re.findall(r'caption="\.\./report/([\w.]+)"', rules)) | {"workflow.rst"}
    unused = sorted(p.name for p in report.glob("*.rst") if p.name not in captions | named)
    assert not unused, f"caption files no rule and no figure uses: {unused}"


def test_names_paths_and_paper_keys_are_unique_and_the_paper_knows_what_it_shows():
    assert len({(f.rule, f.name) for f in FIGURE_FILES}) == len(FIGURE_FILES)
    assert len({f.path for f in FIGURE_FILES}) == len(FIGURE_FILES)
    keys = [f.paper for f in FIGURE_FILES if f.paper]
    assert len(set(keys)) == len(keys)
    for f in FIGURE_FILES:
        if f.paper and f.per_gesture:
            assert f.shows in ("synthetic", "recording"), f
        else:
            assert f.shows is None, f
        assert f.caption is None or f.category, f  # in the report means somewhere in it
    assert list(paper_figures()) == keys


def test_a_rule_with_no_figure_is_a_named_error():
    with pytest.raises(KeyError, match="plot_gestrue"):
        of_rule("plot_gestrue")


def test_the_workflow_draws_every_registered_figure(tiny_run):
    res = tiny_run / "results"
    for f in FIGURE_FILES:
        found = sorted((res / os.path.dirname(f.path)).glob(os.path.basename(f.path).format(gesture="*") + ".svg"))
        pngs = [p.with_suffix(".png") for p in found]
        assert found and all(p.is_file() for p in pngs), f


TOY_LINE = ('    FigureFile("toy", "plot_summary", "figures/toy", "geometry.rst", "Correlations", paper="toy"),\n')


def test_a_figure_added_to_the_registry_reaches_the_rule_and_the_paper(tmp_path):
    """One line in a copy of the package: the summary rule then writes it (a dry run
    plans it) and the paper cites it, with no other file touched."""
    work = copy_workflow(tmp_path / "wf")
    shutil.copytree(ROOT / "src", work / "src")
    module = work / "src" / "dppla_bench" / "study" / "reporting" / "figure_files.py"
    text = module.read_text()
    anchor = '    FigureFile("stroke_gaps", "plot_stroke_gaps", "figures/stroke_gaps"),\n'
    assert text.count(anchor) == 1
    module.write_text(text.replace(anchor, anchor + TOY_LINE))
    env = {**os.environ, "PYTHONPATH": str(work / "src")}
    cmd = snakemake_command("--dry-run", "results/figures/toy.png", "results/figures/toy.svg")
    proc = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = proc.stdout + proc.stderr
    assert re.search(r"^plot_summary\s+1\s*$", out, re.M), out[-3000:]
    probe = subprocess.run([sys.executable, "-c", "from dppla_bench.study.reporting.paper import FIGURES; "
                            "print(FIGURES['toy'])"], cwd=work, env=env, capture_output=True, text=True)
    assert probe.stdout.strip() == "('figures/toy', None)", probe.stderr
    assert figure_files.__file__.startswith(str(ROOT))  # the original registry is untouched
    assert "toy" not in FIGURES
