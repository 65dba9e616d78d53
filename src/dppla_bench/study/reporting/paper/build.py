"""Build the reproduction paper: values, tables and figures into a build folder, then
Typst (the ``typst`` Python package, offline: no package is downloaded and no system
font is read, so the same inputs give the same PDF on any machine).

The build folder (``<results>/paper/`` by default) is Typst's compile root::

    values.json        every value the text reads (:func:`~.values.paper_values`)
    tables/*.csv       the generated tables
    figures/<key>.svg  the figures the text cites (the study's SVG files, :data:`FIGURES`)
    manuscript/        a copy of the sources (``paper/``: main.typ, template.typ, sections/, refs.bib)
    page1.png          the first page, for the README
"""

from __future__ import annotations

import copy
import datetime
import json
import os
import re
import shutil
import subprocess
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from ....errors import DpplaError
from ....utils import write_text
from ... import claims
from ...pipeline import config as cfgs
from ...pipeline.runs import arm_follows
from ...pipeline.stages import entries
from ..figure_files import paper_figures
from . import values as pv

#: print resolution of the first page's image (pixels per inch)
PRINT_PPI = 150.0
#: the figures the text cites: key -> (the study's file without extension, the gesture it shows),
#: from the figure files' registry
FIGURES: dict[str, tuple[str, str | None]] = paper_figures()
#: a figure wider than this (pt) spans both columns
COLUMN_PT = 300.0


class PaperBuildError(DpplaError, RuntimeError):
    """Typst could not build the paper (its message names a missing value, figure or table)."""


def load_config(paths: Sequence[str | os.PathLike], schema: str | os.PathLike) -> dict[str, Any]:
    """A study's config as the workflow sees it: the files merged in order, validated
    and completed with the schema's defaults.

    Parameters
    ----------
    paths : sequence of path
        ``config/config.yaml`` then any ``--configfile``.
    schema : path
        ``workflow/schemas/config.schema.yaml``.

    Returns
    -------
    dict
    """
    def merge(a: dict[str, Any], b: Mapping[str, Any]) -> None:
        for k, v in b.items():
            if isinstance(v, Mapping) and isinstance(a.get(k), dict):
                merge(a[k], v)
            else:
                a[k] = copy.deepcopy(v)

    conf: dict[str, Any] = {}
    for p in paths:
        with open(p) as fh:
            merge(conf, yaml.safe_load(fh) or {})
    s = cfgs.load_schema(schema)
    conf = cfgs.coerce(conf, s)
    cfgs.validate(conf, s)
    return conf


def shown_gestures(config: Mapping[str, Any]) -> dict[str, str | None]:
    """The gestures the per-gesture figures show: the first family of the plan's domain
    (its first seed) and the first recording of the domain, each one the arm follows.

    Parameters
    ----------
    config : mapping
        The study's validated config.

    Returns
    -------
    dict
        ``{"synthetic": id or None, "recording": id or None}``.
    """
    plan = claims.load_plan(config["plan"])
    es = {g: e for g, e in entries(config).items() if arm_follows(e)}

    def first(kind: str, names: Sequence[str]) -> str | None:
        mine = [(g, e) for g, e in es.items() if e["type"] == kind]
        for n in names:
            for g, e in mine:
                if e["spec"]["name"] == n:
                    return g
        return mine[0][0] if mine else None

    return {"synthetic": first("synthetic", plan.families), "recording": first("recording", plan.recordings)}


def figure_files(study: str | os.PathLike, config: Mapping[str, Any]) -> dict[str, str]:
    """The study's figure files the text cites (SVG), as the workflow names them.

    Parameters
    ----------
    study : path
        The study's folder (``results``).
    config : mapping
        Its validated config.

    Returns
    -------
    dict
        Key of :data:`FIGURES` -> path. A per-gesture figure is left out when the study
        has no such gesture.
    """
    shown = shown_gestures(config)
    out = {}
    for key, (pattern, which) in FIGURES.items():
        if which is not None and shown[which] is None:
            continue
        out[key] = f"{Path(study).as_posix()}/{pattern.format(gesture=shown.get(which) or '')}.svg"
    return out


def figure_inputs(configs: Mapping[str, Mapping[str, Any]]) -> Callable[[Any], dict[str, str]]:
    """An input function of the workflow's rule: :func:`figure_files` as named inputs ``figure_<key>``.

    Parameters
    ----------
    configs : mapping
        Each run's validated config, by its folder (``Runs.configs``).

    Returns
    -------
    callable
        ``wildcards -> {"figure_<key>": path}`` (for ``unpack``).
    """
    def inputs(wildcards: Any) -> dict[str, str]:
        files = figure_files(wildcards.study, configs[wildcards.study])
        return {f"figure_{key}": path for key, path in files.items()}
    return inputs


def has_differentiation(config: Mapping[str, Any]) -> bool:
    """Whether a run checks its differentiation: synthetic gestures and candidates.

    Parameters
    ----------
    config : mapping
        The run's validated config.

    Returns
    -------
    bool
    """
    synthetic = any(e["type"] == "synthetic" for e in entries(config).values())
    return synthetic and bool(config.get("differentiation_candidates"))


def differentiation_input(configs: Mapping[str, Mapping[str, Any]], pattern: str) -> Callable[[Any], list[str]]:
    """An input function: the differentiation table (``pattern``), where the run has one.

    Parameters
    ----------
    configs : mapping
        Each run's validated config, by its folder.
    pattern : str
        The table's path with ``{study}``.

    Returns
    -------
    callable
        ``wildcards -> [path]`` or ``[]``.
    """
    def inputs(wildcards: Any) -> list[str]:
        conf = configs[wildcards.study]
        return [pattern.format(study=wildcards.study)] if has_differentiation(conf) else []
    return inputs


def _svg_size_pt(path: Path) -> tuple[float, float]:
    head = path.read_text(errors="ignore")[:3000]
    wd = re.search(r'width="([\d.]+)pt"', head)
    ht = re.search(r'height="([\d.]+)pt"', head)
    if not (wd and ht):
        raise PaperBuildError(f"{path}: no width and height in pt (a matplotlib SVG has them)")
    return float(wd.group(1)), float(ht.group(1))


def figure_values(files: Mapping[str, str | os.PathLike]) -> dict[str, dict[str, str]]:
    """What the text knows of each figure: its path under the compile root, its width,
    whether it spans both columns, and the gesture it shows (the file's name, for a
    per-gesture figure of :data:`FIGURES`).

    Parameters
    ----------
    files : mapping
        Key -> the SVG file.

    Returns
    -------
    dict
    """
    out = {}
    for key, f in files.items():
        p = Path(f)
        width, height = _svg_size_pt(p)
        per_gesture = FIGURES.get(key, ("", None))[1] is not None
        out[key] = {"path": f"/figures/{key}.svg", "width_pt": f"{width:.1f}", "height_pt": f"{height:.1f}",
                    "wide": "yes" if width > COLUMN_PT else "no",
                    "gesture": p.stem if per_gesture else "all gestures"}
    return out


def _timestamp(repo: Path | None) -> datetime.datetime:
    """The PDF's date: ``SOURCE_DATE_EPOCH``, else the commit's time, else the epoch."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "")
    if not epoch and repo is not None:
        try:
            epoch = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=repo, capture_output=True, text=True,
                                   timeout=10, check=True).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            epoch = ""
    try:
        return datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc)
    except ValueError:
        return datetime.datetime.fromtimestamp(0, datetime.timezone.utc)


def prepare(results_dir: str | os.PathLike, config: Mapping[str, Any], *, manuscript: str | os.PathLike,
            build_dir: str | os.PathLike | None = None, figures: Mapping[str, str | os.PathLike] | None = None,
            configfiles: Sequence[str] = (), repo: str | os.PathLike | None = None,
            run: Mapping[str, str] | None = None) -> tuple[Path, dict[str, Any]]:
    """Lay out the build folder (values, tables, figures, manuscript) without compiling.

    Parameters
    ----------
    results_dir : path
        The study's folder.
    config : mapping
        Its validated config.
    manuscript : path
        The Typst sources (``paper/``).
    build_dir : path or None
        The compile root (default ``<results>/paper``).
    figures : mapping or None
        Key -> the study's SVG (default :func:`figure_files`).
    configfiles, repo, run
        As in :func:`~.values.paper_values`.

    Returns
    -------
    build : Path
        The compile root.
    values : dict
        What ``values.json`` holds.

    Raises
    ------
    MissingInput
        A table, figure or the manuscript is missing.
    """
    results = Path(results_dir)
    src = Path(manuscript)
    if not (src / "main.typ").exists():
        raise pv.MissingInput(f"no manuscript at {src / 'main.typ'}")
    study = pv.load_study(results, config)
    files = dict(figure_files(results, config) if figures is None else figures)
    for key, f in files.items():
        if not Path(f).exists():
            raise pv.MissingInput(f"the paper needs the figure {f} ({key})")
    build = Path(build_dir) if build_dir is not None else results / "paper"
    for sub in ("figures", "tables", "manuscript"):
        shutil.rmtree(build / sub, ignore_errors=True)
    build.mkdir(parents=True, exist_ok=True)
    fig_values = figure_values(files)
    values, tables = pv.paper_values(study, figures=fig_values, configfiles=configfiles, repo=repo, run=run)
    (build / "figures").mkdir()
    for key, f in files.items():
        shutil.copyfile(f, build / fig_values[key]["path"].lstrip("/"))
    pv.write_tables(tables, build / "tables")
    write_text(build / "values.json", json.dumps(values, indent=1) + "\n")
    shutil.copytree(src, build / "manuscript", ignore=shutil.ignore_patterns("*.pdf", "*.png"))
    return build, values


def compile_paper(build: str | os.PathLike, out: str | os.PathLike | None, *, fmt: str = "pdf",
                  ppi: float | None = None, repo: str | os.PathLike | None = None) -> Path | list[bytes]:
    """Compile ``build/manuscript/main.typ`` with ``build`` as the root.

    Parameters
    ----------
    build : path
        The compile root (:func:`prepare`).
    out : path or None
        The file to write; None returns the pages' bytes (PNG: one per page).
    fmt : {"pdf", "png", "svg"}
    ppi : float or None
        Pixels per inch of a PNG.
    repo : path or None
        Where the commit's time is read for the PDF's date.

    Returns
    -------
    Path or list of bytes

    Raises
    ------
    PaperBuildError
        With Typst's message (for a missing value: the key's name).
    """
    import typst

    build = Path(build)
    kwargs: dict[str, Any] = {"root": str(build), "ignore_system_fonts": True, "format": fmt,
                              "sys_inputs": {"values": "/values.json"},
                              "timestamp": _timestamp(Path(repo) if repo is not None else None)}
    if ppi is not None:
        kwargs["ppi"] = ppi
    try:
        if out is None:
            pages = typst.compile(str(build / "manuscript" / "main.typ"), **kwargs)
            return pages if isinstance(pages, list) else [pages]
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        typst.compile(str(build / "manuscript" / "main.typ"), output=str(out), **kwargs)
    except RuntimeError as e:  # typst.TypstError
        raise PaperBuildError(f"the paper did not build: {e}") from e
    return Path(out)


def first_page_png(pdf: str | os.PathLike, out_png: str | os.PathLike, *, ppi: float = PRINT_PPI,
                   page: int = 1) -> Path:
    """One page of a PDF as a PNG (the README's image), rendered by Typst.

    Parameters
    ----------
    pdf : path
        The built PDF.
    out_png : path
    ppi : float
        Pixels per inch.
    page : int
        1-based.

    Returns
    -------
    Path
        ``out_png``.
    """
    import typst

    src = Path(pdf).resolve()
    doc = (f'#set page(width: auto, height: auto, margin: 0pt, fill: white)\n'
           f'#image("/{src.name}", page: {int(page)})\n').encode()
    png = typst.compile(doc, format="png", ppi=ppi, root=str(src.parent), ignore_system_fonts=True)
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(png if isinstance(png, bytes) else png[0])
    return out


def build_paper(results_dir: str | os.PathLike, out_pdf: str | os.PathLike, config: Mapping[str, Any], *,
                manuscript: str | os.PathLike = "paper", build_dir: str | os.PathLike | None = None,
                figures: Mapping[str, str | os.PathLike] | None = None, configfiles: Sequence[str] = (),
                repo: str | os.PathLike | None = None, run: Mapping[str, str] | None = None,
                page_png: str | os.PathLike | None = None) -> Path:
    """Build the paper's PDF from a study's folder.

    Parameters
    ----------
    results_dir : path
        The study's folder (``results``).
    out_pdf : path
        The PDF (``results/paper.pdf``).
    config : mapping
        The study's validated config (:func:`load_config` outside the workflow).
    manuscript : path
        The Typst sources.
    build_dir : path or None
        The compile root (default ``<results>/paper``).
    figures : mapping or None
        Key -> the study's SVG (default :func:`figure_files`).
    configfiles : sequence of str
        The config files of the run (listed with their digests).
    repo : path or None
        Where git is asked for the commit (default: the current folder, else the package's tree).
    run : mapping or None
        The recorded ``make reproduce`` (default: read from ``benchmarks/runs.csv``).
    page_png : path or None
        Where to write the first page as a PNG (:data:`PRINT_PPI`), if anywhere.

    Returns
    -------
    Path
        ``out_pdf``.

    Raises
    ------
    MissingInput
        A table, figure, the config's plan or the manuscript is missing.
    PaperBuildError
        Typst failed (its message names the missing value).
    """
    build, _ = prepare(results_dir, config, manuscript=manuscript, build_dir=build_dir, figures=figures,
                       configfiles=configfiles, repo=repo, run=run)
    pdf = compile_paper(build, out_pdf, repo=repo)
    assert isinstance(pdf, Path)
    if page_png is not None:
        first_page_png(pdf, page_png)
    return pdf


def cited_figures(build: str | os.PathLike) -> pd.DataFrame:
    """The images Typst places in the paper (Typst's query of ``image`` elements).

    Parameters
    ----------
    build : path
        The compile root.

    Returns
    -------
    pandas.DataFrame
        One row per placed image: ``source`` (its path under the root).
    """
    import typst

    build = Path(build)
    placed = json.loads(typst.query(str(build / "manuscript" / "main.typ"), "image", root=str(build),
                                    ignore_system_fonts=True, sys_inputs={"values": "/values.json"}))
    return pd.DataFrame({"source": [p["source"] for p in placed]})
