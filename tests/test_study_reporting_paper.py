"""The reproduction paper (issue 21): built by the workflow from the tiny study, it says
what the tables and ``summary.md`` say, changes when a table changes, and fails loudly
(naming the key) rather than print a placeholder.

The slow tests read the tiny study's run (the ``tiny_run`` fixture: the paper is one of
a full run's outputs); the others need no run.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import unicodedata
from pathlib import Path

import pandas as pd
import pytest

from conftest import ROOT

from dppla_bench.study.reporting import paper
from dppla_bench.study.reporting.paper import _words as words
from dppla_bench.study.reporting.paper import values as pv
from dppla_bench.study.reporting.summary import HEADLINE

pypdf = pytest.importorskip("pypdf")
pytest.importorskip("typst")

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
#: how the template typesets the plain-text symbols of the tables, as the PDF's text reads them
SYMBOLS = {"V_Tg": "VTg", "K_Tg": "KTg", "A_Tg": "ATg", "P_Tg": "PTg", "v kappa": "vκ"}


def normalise(s: str) -> str:
    """NFKC (ligatures), minus signs as hyphens, >= for the typeset sign, no zero-width
    spaces, one space."""
    s = unicodedata.normalize("NFKC", s)
    s = s.replace("\u2212", "-").replace("\u2011", "-").replace("\u2265", ">=").replace("\u200b", "")
    return re.sub(r"\s+", " ", s)


def pdf_text(path: Path) -> str:
    """The PDF's text without the running header and page numbers, normalised."""
    pages = []
    for i, page in enumerate(pypdf.PdfReader(str(path)).pages):
        lines = (page.extract_text() or "").splitlines()
        if lines and re.fullmatch(r"\s*\d+\s*", lines[-1]):
            lines = lines[:-1]
        if i > 0 and lines:
            lines = lines[1:]
        pages.append("\n".join(lines))
    text = re.sub(r"(?<=\w)-\n(?=\w)", "-", "\n".join(pages))
    return normalise(text)


def typeset(s: str) -> str:
    s = normalise(s)
    for plain, shown in SYMBOLS.items():
        s = s.replace(plain, shown)
    return s


def contains(text: str, sentence: str, gap: int = 2500) -> bool:
    """``sentence`` stands in ``text``, clause by clause; a clause may be cut once by a
    float (a caption or table the text flows around, at most ``gap`` characters)."""
    for clause in (c for c in re.split(r"(?<=[.;:]) ", typeset(sentence)) if c):
        if clause in text:
            continue
        ws = clause.split(" ")
        for k in range(3, len(ws) - 1):
            head, tail = " ".join(ws[:k]), " ".join(ws[k:])
            i = text.find(head + " ")
            while i >= 0:
                j = text.find(" " + tail, i + len(head))
                if 0 <= j <= i + len(head) + gap:
                    break
                i = text.find(head + " ", i + 1)
            if i >= 0:
                break
        else:
            return False
    return True


def test_contains_allows_one_float_cut_and_no_other_change():
    text = "the claim is inconclusive: pooled 0.983 at Figure 2. A caption. rate 0.95 (the worst). Next."
    assert contains(text, "the claim is inconclusive: pooled 0.983 at rate 0.95 (the worst).")
    assert not contains(text, "the claim is inconclusive: pooled 0.984 at rate 0.95 (the worst).")
    assert not contains(text, "the claim is reproduced: pooled 0.983 at rate 0.95 (the worst).")


# -- without a run ----------------------------------------------------------------------------

ROW = {"claim": "velocity", "paper": "r close to 1 at every rate 0.50-0.95", "reading": "r >= 0.95 at every rate",
       "reference": "estimated", "verdict": "inconclusive", "n_units": 2, "units": "a, b", "at": 0.95,
       "value": 0.98283, "low": -0.99371, "high": 0.99999, "corrected_low": -1.0, "corrected_high": 1.0,
       "p": 0.2, "p_adjusted": 0.59983, "correction": "holm", "level": 0.99}


def test_the_abstract_sentence_reads_the_primary_row_as_the_summary_writes_it():
    s = pv.abstract_sentence(ROW, "Velocity", "r")
    assert s == ("Velocity (r close to 1 at every rate 0.50-0.95): inconclusive, pooled r 0.983 at rate 0.95, "
                 "95% interval [-0.994, 1.000] (corrected p 0.6).")
    assert pv.abstract_sentence({**ROW, "verdict": "n/a"}, "Velocity", "r").endswith("n/a, as no unit of the "
                                                                                    "domain has it.")


def test_the_words():
    assert words.plain("- **Velocity** (x): **contradicted**: see `tables/a.csv`.") == \
        "Velocity (x): contradicted: see tables/a.csv."
    assert words.num(float("nan")) == "n/a" and words.num(None) == "n/a" and words.num(0.12345) == "0.123"
    assert words.span([0.3, 0.1, float("nan")]) == "0.100 to 0.300" and words.span([]) == "n/a"
    assert words.listing(["a", "b", "c"]) == "a, b and c" and words.plural(1, "family", "families") == "1 family"
    assert words.seconds(90) == "90 s" and words.seconds(600) == "10.0 min"


def test_a_unit_table_groups_the_scopes_and_puts_both_references_side_by_side():
    v = pd.DataFrame([
        {"unit": "reach-0.5mm", "scope": "domain", "source": "synthetic", "n_seeds": 2, "claim": "velocity",
         "reference": "estimated", "verdict": "reproduced", "at": 0.8, "value": 0.99, "low": 0.97, "high": 1.0},
        {"unit": "reach-0.5mm", "scope": "domain", "source": "synthetic", "n_seeds": 2, "claim": "velocity",
         "reference": "exact", "verdict": "inconclusive", "at": 0.5, "value": 0.9, "low": 0.1, "high": 0.99},
        {"unit": "salsa_09", "scope": "domain", "source": "recorded", "n_seeds": 1, "claim": "velocity",
         "reference": "estimated", "verdict": "exceeded", "at": 0.95, "value": 0.999, "low": 0.998, "high": 1.0},
        {"unit": "reach_cs-0.5mm", "scope": "control", "source": "synthetic", "n_seeds": 2, "claim": "velocity",
         "reference": "estimated", "verdict": "n/a", "at": float("nan"), "value": float("nan"),
         "low": float("nan"), "high": float("nan")},
    ])
    rows = pv.unit_table(v, "velocity", "estimated")
    assert rows[0] == ["unit", "against the estimated measures", "against the exact truth"]
    assert rows[1][0].startswith(pv.GROUP) and rows[4][0] == pv.GROUP + "controls"
    assert rows[2] == ["reach-0.5mm\n2 seeds", "reproduced at 0.80\n0.990 [0.970, 1.000]",
                       "inconclusive at 0.50\n0.900 [0.100, 0.990]"]
    assert rows[3] == ["salsa_09\nrecording", "exceeded at 0.95\n0.999 [0.998, 1.000]", "\u2013"]
    assert rows[5][1] == "n/a\nn/a"
    # a zero-width interval (a kappa never bootstrapped: the point for both bounds) is no interval
    kappa = v.iloc[[0]].assign(claim="segmentation", low=0.7, high=0.7, value=0.7)
    assert pv.unit_table(kappa, "segmentation", "estimated")[2][1] == "reproduced at 0.80\n0.700 no interval"
    assert pv.interval(0.6, 0.8) == "[0.600, 0.800]" and pv.interval(0.7, 0.7) == "no interval"


def test_the_config_digest_is_canonical():
    assert pv.config_digest({"a": 1, "b": [1, 2]}) == pv.config_digest({"b": [1, 2], "a": 1})
    assert pv.config_digest({"a": 1}) != pv.config_digest({"a": 2})


def test_the_shown_gestures_are_the_domains_first_family_and_recording():
    conf = paper.load_config([ROOT / "config" / "config.yaml"], SCHEMA)
    shown = paper.shown_gestures(conf)
    assert shown == {"synthetic": "reach_s1-0.5mm", "recording": "tennis_serve"}
    files = paper.figure_files("results", conf)
    assert files["wrist"] == "results/figures/fig6_wrist/tennis_serve.svg"
    assert files["domain"] == "results/figures/fig3_correlation_vs_rate.svg"
    assert set(files) == set(paper.FIGURES)


def test_a_recorded_run_is_read_from_runs_csv(tmp_path):
    assert paper.recorded_run(tmp_path) == {}
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "runs.csv").write_text(
        "name,command,cores,seconds,returncode\nreproduce,x,2,451.2,0\nsweep a,x,2,10,0\nreproduce,x,2,9,1\n")
    assert paper.recorded_run(tmp_path) == {"name": "reproduce", "seconds": "451.2", "cores": "2"}


def test_the_rate_distortion_grid_reads_its_columns_defensively():
    """New columns and schemes (the compression benchmark grows) change nothing but add a line."""
    from dppla_bench.figures import fig_rate_distortion_grid

    rows = [{"gesture": g, "scheme": s, "share": x, "rmse": 0.001 * k / x, "status": st, "max_euclid": 0.01,
             "max_channel": 0.02}
            for g in ("a", "b", "c", "d", "e") for k, (s, st) in enumerate(
                [("dppla_linear", "ok"), ("dppla_bezier", "ok"), ("a_new_scheme", "ok"),
                 ("blender_ratio", "Blender 4.2.23 LTS"), ("blender_error", "not installed")], 1)
            for x in (0.05, 0.2)]
    fig, axes = fig_rate_distortion_grid(pd.DataFrame(rows))
    assert axes.shape == (2, 4) and not axes[1, 3].get_visible()
    labels = {t.get_text() for t in fig.legends[0].get_texts()}
    assert labels == {"DPPLA, linear", "DPPLA, Bezier", "a new scheme", "Blender Decimate (ratio)"}


# -- from the tiny study's run ------------------------------------------------------------------

def _config(work: Path) -> dict:
    return paper.load_config([work / "config" / "config.yaml", work / "config" / "test.yaml"], SCHEMA)


@pytest.fixture(scope="module")
def built(tiny_run):
    res = tiny_run / "results"
    return {"work": tiny_run, "results": res, "pdf": res / "paper.pdf", "build": res / "paper",
            "values": json.loads((res / "paper" / "values.json").read_text()), "text": pdf_text(res / "paper.pdf")}


@pytest.mark.slow
def test_the_run_builds_the_paper(built):
    assert len(pypdf.PdfReader(str(built["pdf"])).pages) >= 6
    assert (built["build"] / "tables" / "claims.csv").exists()
    assert built["values"]["claim_ids"] == list(pd.read_csv(built["results"] / "tables" / "primary.csv")["claim"])
    log = (built["results"] / "logs" / "build_paper.log").read_text()
    assert "built in" in log


@pytest.mark.slow
def test_every_leaf_of_the_values_is_a_string(built):
    def walk(x, path):
        if isinstance(x, dict):
            for k, y in x.items():
                walk(y, f"{path}.{k}")
        elif isinstance(x, list):
            for i, y in enumerate(x):
                walk(y, f"{path}.{i}")
        else:
            assert isinstance(x, str), f"{path} is {type(x).__name__}"
    walk(built["values"], "")


@pytest.mark.slow
def test_each_claim_stands_in_the_pdf_as_in_the_summary(built):
    """Each claim's sentence of summary.md's headline, its verdict word and its number."""
    text = built["text"]
    head = (built["results"] / "summary.md").read_text().split(HEADLINE[0])[1].split(HEADLINE[1])[0]
    primary = pv.claims.read_back(pd.read_csv(built["results"] / "tables" / "primary.csv"))
    for _, r in primary.iterrows():
        line = next(ln for ln in head.splitlines() if ln.startswith("- **") and f"the paper: {r['paper']}" in ln)
        assert contains(text, words.plain(line)), f"{r['claim']}: summary.md's sentence is not in the PDF"
        c = built["values"]["claims"][r["claim"]]
        assert contains(text, c["abstract"]), f"{r['claim']}: its abstract sentence is not in the PDF"
        assert f"Verdict: {r['verdict']}." in text
        if r["verdict"] != "n/a":
            number = f"pooled {r['value']:.3f} at rate {r['at']:.2f} (the worst), 95% interval " \
                     f"[{r['low']:.3f}, {r['high']:.3f}]"
            assert number in line and contains(text, number)  # a float may cut the sentence
    assert contains(text, built["values"]["abstract"]["tally"])


@pytest.mark.slow
def test_no_placeholder_or_unresolved_reference(built):
    text = built["text"]
    for bad in ("??", "TODO", "FIXME", "XXX", "{", "}"):
        assert bad not in text, bad
    for word in (r"\bnone\b", r"\bNone\b", r"\bnan\b", r"\bNaN\b", r"\bnull\b", r"\binf\b"):
        m = re.search(word, text)
        assert m is None, f"{word!r} in the PDF: ...{text[max(0, m.start() - 60):m.end() + 30]}..."


@pytest.mark.slow
def test_every_cited_figure_and_table_is_in_the_pdf(built):
    placed = set(paper.cited_figures(built["build"])["source"])
    wanted = {f["path"] for f in built["values"]["figures"].values()}
    assert wanted == placed, f"figures not placed: {wanted - placed}; placed but not listed: {placed - wanted}"
    for s in placed:
        assert (built["build"] / s.lstrip("/")).stat().st_size > 1000, s
    text = built["text"]
    captions = {int(n) for n in re.findall(r"Figure (\d+)\. ", text)}
    assert captions == set(range(1, len(placed) + 1)), captions
    assert {int(n) for n in re.findall(r"Figure (\d+)", text)} <= captions
    tables = {int(n) for n in re.findall(r"Table (\d+)\. ", text)}
    assert tables and {int(n) for n in re.findall(r"Table (\d+)", text)} <= tables
    assert "Section" in text and "References" in text


def _editable_copy(src: Path, dst: Path) -> Path:
    """A results folder whose tables can be edited: tables and summary copied, the rest linked."""
    dst.mkdir(parents=True)
    shutil.copytree(src / "tables", dst / "tables", ignore=shutil.ignore_patterns("gestures"))
    shutil.copy(src / "summary.md", dst / "summary.md")
    for name in ("figures", "benchmarks", "logs"):
        if (src / name).exists():
            (dst / name).symlink_to((src / name).resolve())
    return dst


@pytest.mark.slow
def test_changing_a_table_changes_the_text_and_a_flipped_claim_the_abstract(built, tmp_path):
    res = _editable_copy(built["results"], tmp_path / "results")
    primary = pv.claims.read_back(pd.read_csv(res / "tables" / "primary.csv"))
    k = 0
    old = built["values"]["claims"][primary.loc[k, "claim"]]
    flipped = "reproduced" if old["verdict"] != "reproduced" else "contradicted"
    primary.loc[k, ["value", "low", "high", "verdict"]] = [0.1234, 0.0111, 0.2357, flipped]
    primary.to_csv(res / "tables" / "primary.csv", index=False)
    conf = _config(built["work"])
    pdf = paper.build_paper(res, tmp_path / "paper.pdf", conf, manuscript=built["work"] / "paper",
                            build_dir=tmp_path / "build", run={})
    text = pdf_text(pdf)
    new = json.loads((tmp_path / "build" / "values.json").read_text())["claims"][primary.loc[k, "claim"]]
    assert new["verdict"] == flipped != old["verdict"]
    assert "0.123 [0.011, 0.236]" in text and f"Verdict: {flipped}." in text
    assert contains(text, new["abstract"]) and not contains(text, old["abstract"])
    assert new["abstract"] in json.loads((tmp_path / "build" / "values.json").read_text())["abstract"]["sentences"]


@pytest.mark.slow
def test_a_missing_value_fails_the_build_naming_its_key(built, tmp_path):
    b = tmp_path / "build"
    shutil.copytree(built["build"], b, symlinks=True)
    values = json.loads((b / "values.json").read_text())
    cid = values["claim_ids"][0]
    del values["claims"][cid]["verdict"]
    (b / "values.json").write_text(json.dumps(values))
    with pytest.raises(paper.PaperBuildError, match=rf"claims\.{cid}\.verdict"):
        paper.compile_paper(b, tmp_path / "paper.pdf")


@pytest.mark.slow
def test_a_missing_table_or_figure_fails_naming_it(built, tmp_path):
    res = _editable_copy(built["results"], tmp_path / "results")
    (res / "tables" / "primary.csv").unlink()
    conf = _config(built["work"])
    with pytest.raises(paper.MissingInput, match="primary.csv"):
        paper.build_paper(res, tmp_path / "paper.pdf", conf, manuscript=built["work"] / "paper",
                          build_dir=tmp_path / "build")
    with pytest.raises(paper.MissingInput, match="fig3_units"):
        paper.build_paper(built["results"], tmp_path / "paper.pdf", conf, manuscript=built["work"] / "paper",
                          build_dir=tmp_path / "build2",
                          figures={"units": str(tmp_path / "figures" / "fig3_units.svg")})


@pytest.mark.slow
def test_the_first_page_as_png(built, tmp_path):
    png = paper.first_page_png(built["pdf"], tmp_path / "page1.png", ppi=40)
    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    assert (int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")) == (340, 440)  # US letter


@pytest.mark.slow
def test_the_paper_is_rebuilt_when_its_manuscript_changes_and_only_then(built):
    from workflow_support import planned_jobs

    assert planned_jobs(built["work"]) == {}
    src = built["work"] / "paper" / "sections" / "limitations.typ"
    text, stat = src.read_text(), src.stat()
    try:
        src.write_text(text + "\n")
        assert planned_jobs(built["work"]) == {"build_paper": 1}
    finally:
        src.write_text(text)
        os.utime(src, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    assert planned_jobs(built["work"]) == {}


def test_the_readme_links_the_paper_and_shows_its_first_page():
    text = (ROOT / "README.md").read_text()
    assert "](results/paper.pdf)" in text
    assert "![The first page of the reproduction paper](docs/paper-page1.png)" in text
    png = ROOT / "docs" / "paper-page1.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", "run `make readme` (after `make paper`)"


def test_the_tally_the_abstract_and_the_limitations_name_the_five_levels():
    assert pv.tally_phrase({"reproduced": 1, "contradicted": 2}) == \
        "1 reproduced, 0 exceeded, 0 inconclusive, 2 contradicted and 0 n/a"
    assert set(pv.SHORT) == set(pv.VERDICTS) and len(set(pv.SHORT.values())) == len(pv.VERDICTS)
    a = pv.abstract_values(["a", "b"], {"a": {"verdict": "inconclusive", "abstract": "A."},
                                        "b": {"verdict": "contradicted", "abstract": "B."}})
    assert a["tally"] == ("Of the paper's 2 claims, 0 are reproduced, 0 exceeded, 1 inconclusive, 1 contradicted "
                          "and 0 n/a.")
    assert a["counts"]["inconclusive"] == "1" and a["counts"]["contradicted"] == "1"
    drop = {**ROW, "verdict": "contradicted", "fall_at": 0.95, "plateau": 0.99, "fall_value": 0.84,
            "fall_drop": 0.151, "fall_low": 0.08, "fall_high": 0.222}
    assert pv._fall_phrase(drop) == ("the fall comes at rate 0.95: r 0.840 against a plateau of 0.990 over the "
                                     "rates before, a drop of 0.151 [0.080, 0.222]")
    assert pv._fall_phrase(ROW) == "" and "never falls" in pv._fall_phrase({**ROW, "plateau": 0.9, "fall_at": None})


def _comparisons_study():
    import dataclasses

    import numpy as np

    from conftest import PLAN
    from dppla_bench.study import claims

    plan = dataclasses.replace(claims.load_plan(PLAN), families=tuple(f"fam{k}" for k in range(4)),
                               controls=("ctl0", "ctl1", "ctl2"), recordings=(), segmentation=("kappa_w",))
    rates = [0.5, 0.6, 0.7, 0.8, 0.9, 0.95]
    paired, seg = [], []
    for names, d in ((plan.families, 0.05), (plan.controls, -0.1)):
        for k, n in enumerate(names):
            for base in plan.baselines:
                paired.append(pd.DataFrame({"gesture": f"{n}_s1", "family": f"{n}-u", "seed": 1,
                                            "source": "synthetic", "name": n, "method": "dppla", "baseline": base,
                                            "rate": rates, "measure": "velocity", "reference": "estimated",
                                            "diff": d + 0.002 * k, "diff_low": np.nan, "diff_high": np.nan}))
            for m in ("dppla", *plan.baselines):
                seg.append({"gesture": f"{n}_s1", "family": f"{n}-u", "seed": 1, "source": "synthetic", "name": n,
                            "method": m, "rate": 0.80, "kappa_w": (0.8 if m == "dppla" else 0.6) + 0.01 * k})
    comp = claims.comparisons(pd.concat(paired, ignore_index=True), pd.DataFrame(seg), None, plan,
                              method="dppla")
    return pv.Study(results=Path("."), config={}, plan=plan, tables={"comparisons": comp}, summary="",
                    method="dppla")


def test_the_comparisons_say_how_they_are_paired_and_report_the_controls_apart():
    study = _comparisons_study()
    vel, kappa = pv._compared(study, "velocity"), pv._compared(study, "kappa_w")
    assert vel.startswith("Paired on the same bootstrap windows") and "at rate 0.90:" in vel
    assert "at rate 0.95:" in vel and "at the rates 0.50-0.95:" in vel
    assert "On the controls, corrected apart" in vel
    assert "same windows" not in kappa and kappa.startswith("Paired by gesture") and "no windows" in kappa
    values, rows = pv.comparison_values(study)
    comp = study.tables["comparisons"]
    assert values["n"] == str(int((comp["domain"] == "domain").sum()))
    assert values["controls_n"] == str(int((comp["domain"] == "controls").sum()))
    assert values["rates"] == "0.80, 0.90 and 0.95" and int(values["controls_worse"]) > 0
    groups = [r[0] for r in rows if r[0].startswith(pv.GROUP)]
    assert groups.index(pv.GROUP + "velocity r (controls, corrected apart)") > groups.index(pv.GROUP + "velocity r")
    assert {r[1] for r in rows[1:] if r[1]} >= {"0.80", "0.90", "0.95", "0.50-0.95"}
