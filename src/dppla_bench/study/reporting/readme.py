"""The README's generated block, ``docs/summary.md`` and the docs' methods table.

The README carries one generated block, the study at a glance (:func:`glance`: the
claims' table from ``tables/primary.csv``, the comparisons with the baselines from
``tables/comparisons.csv`` and ``tables/differences.csv``, the compression table from
``tables/compression_summary.csv`` and the wall time of ``make reproduce``, between
:data:`GLANCE_BEGIN` and :data:`GLANCE_END`); ``docs/summary.md`` carries it too, with
the long sentences of what ``make reproduce`` and the other commands measured.

The docs' methods table is built from the method specs (:func:`methods_table`).

``python -m dppla_bench.study.reporting.readme`` (``make readme``) builds ``docs/summary.md`` from
``results/summary.md`` (the study's headline, written by the workflow) and the tables
``make reproduce`` writes: the at-a-glance block first, then the summary with the lines
of :data:`SOURCES` (its wall time in ``results/benchmarks/runs.csv``, the compression
verdicts in ``results/tables/compression_summary.csv``) in its headline (between
:data:`BEGIN` and :data:`END`), then the numbers of other commands (sweeps, the SLURM
test, the corpus, the engine benchmark; :data:`OTHER_SOURCES`, between
:data:`OTHER_BEGIN` and :data:`OTHER_END`), each line naming the command and the machine
recorded beside the numbers (:func:`dppla_bench.utils.machine`); then it rewrites the
README's block (:func:`update_readme`). A test checks that the README and
``docs/summary.md`` agree.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Mapping
from typing import Any

import pandas as pd

from ... import methods
from ...errors import InputError
from ...utils import write_text
from ..analyses.compression_summary import compression_lines
from ..claims import read_back
from .summary import HEADLINE, baselines_line, beyond_line

#: the markers of the README's measured block
BEGIN = "<!-- measured:begin (generated from results/summary.md; do not edit) -->"
END = "<!-- measured:end -->"
OTHER_BEGIN = "<!-- other:begin (generated from results/benchmarks/ by `make readme`; do not edit) -->"
OTHER_END = "<!-- other:end -->"
GLANCE_BEGIN = "<!-- glance:begin (generated from results/tables/ by `make readme`; do not edit) -->"
GLANCE_END = "<!-- glance:end -->"


def _csv(path: str) -> pd.DataFrame | None:
    return pd.read_csv(path) if os.path.isfile(path) else None


def on_machine(row: Mapping[str, Any]) -> str:
    """``on node (2 CPUs, Linux-...), 2026-12-17``: the machine recorded beside a number.

    Parameters
    ----------
    row : mapping
        A table row with the columns of :func:`dppla_bench.utils.machine` (or without: old tables).

    Returns
    -------
    str
    """
    if not isinstance(row.get("node"), str) or not row.get("node"):
        return "on a machine not recorded"
    load = row.get("load")
    busy = f", load {float(load):.1f}" if load is not None and str(load) not in ("", "nan") else ""
    cpus = int(float(row["cpus"]))
    return f"on {row['node']} ({cpus} CPUs{busy}, {row['platform']}), {str(row['when'])[:10]}"


def _last_runs(runs: pd.DataFrame) -> pd.DataFrame:
    ok = runs[runs["returncode"] == 0]
    return ok.groupby("name", sort=False).last()


def run_times(runs: pd.DataFrame) -> list[str]:
    """Wall time of the last successful ``make reproduce``, on its machine.

    Parameters
    ----------
    runs : pandas.DataFrame
        The table ``runs.csv`` (``name, command, cores, seconds, returncode``, the machine).

    Returns
    -------
    list of str
        A Markdown bullet, or none.
    """
    last = _last_runs(runs)
    if "reproduce" not in last.index:
        return []
    r = last.loc["reproduce"]
    minutes = float(r["seconds"]) / 60
    return [f"- `make reproduce` (the whole study, {int(r['cores'])} cores): {minutes:.1f} min wall-clock, "
            f"{on_machine(r)}."]


def rule_times(table: pd.DataFrame) -> list[str]:
    """The line of the per-rule table (:func:`dppla_bench.study.reporting.jobs.rule_table`):
    where the job time went, the cost of a job and the largest peak memory.

    Parameters
    ----------
    table : pandas.DataFrame
        ``benchmarks/rules.csv``.

    Returns
    -------
    list of str
        One bullet, or none without rows.
    """
    rules = table[table["rule"] != "all"]
    if rules.empty:
        return []
    total = table[table["rule"] == "all"].iloc[0]
    top = "; ".join(f"{r.rule} {r.jobs} jobs {r.wall_s:.0f} s" for r in rules.head(5).itertuples())
    big = rules.loc[rules["max_rss_mb"].idxmax()]
    return [f"- Where the job time went (`benchmarks/rules.csv`, {int(total['jobs'])} jobs, {total['wall_s']:.0f} "
            f"job-seconds, {total['cpu_s']:.0f} CPU-seconds): {top}; the largest peak memory of a job "
            f"{big['max_rss_mb']:.0f} MB ({big['rule']})."]


def sweep_times(runs: pd.DataFrame) -> list[str]:
    """Wall time of each sweep's last successful ``make sweep``, on its machine.

    Parameters
    ----------
    runs : pandas.DataFrame
        As in :func:`run_times`.

    Returns
    -------
    list of str
        One Markdown bullet per sweep.
    """
    out = []
    for name, r in _last_runs(runs).iterrows():
        if name.startswith("sweep "):
            sweep, _, config = name[6:].partition(" ")
            seconds = float(r["seconds"])
            out.append(f"- `make sweep NAME={sweep} CONFIG={config}`: {seconds:.0f} s, {on_machine(r)}.")
    return out


def slurm(table: pd.DataFrame) -> list[str]:
    """The tiny study through SLURM against a local run, on the machine of the test.

    Parameters
    ----------
    table : pandas.DataFrame
        The table ``slurm.csv`` (``metric, value``, with the machine's rows).

    Returns
    -------
    list of str
        Markdown bullets; none when the table has no SLURM wall time.
    """
    v = dict(zip(table["metric"], table["value"]))
    if "slurm_wall_s" not in v:
        return []
    t = {k: float(v[k]) for k in ("slurm_wall_s", "local_wall_s", "slurm_over_local")}
    return [f"- `pytest -m slow tests/test_workflow_slurm.py` (a one-node SLURM cluster, `.ci/slurm/`): the tiny "
            f"study in {t['slurm_wall_s']:.0f} s through `--profile profiles/slurm` against "
            f"{t['local_wall_s']:.0f} s locally ({t['slurm_over_local']:.1f}x), {on_machine(v)}."]


def corpus(table: pd.DataFrame) -> list[str]:
    """The corpus's recordings per minute, locally or through SLURM.

    Parameters
    ----------
    table : pandas.DataFrame
        ``corpus.csv``: a row per way the corpus was run (``test, where, recordings,
        segment_s, seconds, per_minute``, the machine).

    Returns
    -------
    list of str
        A Markdown bullet per row.
    """
    return [f"- `{r['test']}` ({int(r['recordings'])} recordings of {float(r['segment_s']):g} s, "
            f"{r['where']}): {float(r['per_minute']):.1f} recordings per minute "
            f"({float(r['seconds']):.0f} s), {on_machine(r)}." for _, r in table.iterrows()]


def engine(table: pd.DataFrame) -> list[str]:
    """Exact DPPLA's time at the benchmark's largest size, and at the wide runs' dimension
    (a whole skeleton) where there are any, on the benchmark's machine.

    Parameters
    ----------
    table : pandas.DataFrame
        The table ``engine.csv`` (with the machine's columns, and ``configs``: the
        config files of the run).

    Returns
    -------
    list of str
        A Markdown bullet, or none.
    """
    from .bench import REFERENCE, wide_runs

    every = table[table["method"] == REFERENCE]
    if every.empty:
        return []
    d = int(every["d"].min())
    ex = every[every["d"] == d]
    ex = ex[ex["n"] == ex["n"].max()]
    r = ex.iloc[0]
    command = "make ci-report" if "test.yaml" in str(r.get("configs", "")) else "make bench"
    times = ", ".join(f"{x.seconds:.3g} s at rate {x.rate:g}" for x in ex.itertuples())
    skeleton = ""
    wide = wide_runs(table).sort_values("n")
    if not wide.empty:
        skeleton = f"; at d = {int(wide['d'].iloc[0])} (a whole skeleton): " + ", ".join(
            f"{x.seconds:.3g} s at n = {x.n}, rate {x.rate:g}" for x in wide.itertuples())
    return [f"- `{command}` (the engine benchmark, `results/benchmarks/engine.csv`): exact DPPLA at "
            f"n = {int(r['n'])}, {d}-D: {times}{skeleton}, {on_machine(r)}."]


#: what `make reproduce` writes: (path under results/, reader of the lines it gives)
SOURCES: list[tuple[str, Callable[[pd.DataFrame], list[str]]]] = [
    ("benchmarks/runs.csv", run_times),
    ("benchmarks/rules.csv", rule_times),
    ("tables/compression_summary.csv", compression_lines),
]
#: what other commands write
OTHER_SOURCES: list[tuple[str, Callable[[pd.DataFrame], list[str]]]] = [
    ("benchmarks/runs.csv", sweep_times),
    ("benchmarks/slurm.csv", slurm),
    ("benchmarks/corpus.csv", corpus),
    ("benchmarks/engine.csv", engine),
]


def methods_table() -> str:
    """The methods table of the docs' page "The method", one row per registered method,
    from its spec (``docs/hooks.py`` puts it in the page when the site is built).

    Returns
    -------
    str
        A Markdown table.
    """
    yes = {True: "yes", False: "no"}
    rows = ["| method | role | options (default) | needs `fs` | n = 100000 | smooth keys "
            "| what it is |", "|---|---|---|---|---|---|---|"]
    for name, s in methods.SPECS.items():
        opts = ", ".join(f"`{k}={v!r}`" for k, v in s.defaults().items()) or "none"
        rows.append(f"| `{name}` | {s.role} | {opts} | {yes['fs' in s.study_inputs]} | {yes[s.scales_to_100k]} "
                    f"| {yes[s.smooth]} | {s.summary} |")
    return "\n".join(rows)


def _interval(r: Mapping[str, Any]) -> str:
    return f"{r['value']:.3f} [{r['corrected_low']:.3f}, {r['corrected_high']:.3f}]"


def claims_table(primary: pd.DataFrame) -> list[str]:
    """The README's table of the claims: one row per claim of ``tables/primary.csv``.

    Parameters
    ----------
    primary : pandas.DataFrame
        The primary endpoints (``claim, paper, verdict, at, value, corrected_low,
        corrected_high, threshold, holds_at``).

    Returns
    -------
    list of str
        Markdown lines: the claim, what the paper says, the threshold tested, the
        verdict, the pooled value with its corrected interval at the claim's worst rate,
        and the rates where the corrected lower bound clears the threshold.
    """
    out = ["| claim | the paper | tested | verdict | pooled [corrected interval], worst rate | holds at |",
           "|---|---|---|---|---|---|"]
    for r in primary.to_dict("records"):
        holds = r.get("holds_at")
        holds = "none" if not isinstance(holds, str) or not holds else holds
        value = _interval(r) if pd.notna(r.get("value")) else "n/a"
        at = f" at {r['at']:.2f}" if pd.notna(r.get("at")) else ""
        out.append(f"| {r['claim']} | {r['paper']} | >= {r['threshold']:g} | **{r['verdict']}** | {value}{at} "
                   f"| {holds} |")
    return out


def compression_table(summary: pd.DataFrame) -> list[str]:
    """The README's table of the compression verdicts (``tables/compression_summary.csv``).

    Parameters
    ----------
    summary : pandas.DataFrame
        :func:`~dppla_bench.study.analyses.compression_summary.compression_summary`.

    Returns
    -------
    list of str
        Markdown lines: against the peers and against Blender, the cases, those where
        the best DPPLA scheme meets the goal on all three errors, and the range of the
        peer's RMSE over DPPLA's; then where a peer wins, by how much. Empty without rows.
    """
    if summary.empty:
        return []
    out = ["| against | cases | DPPLA meets the goal on RMSE, largest and channel error | peer RMSE / DPPLA RMSE |",
           "|---|---|---|---|"]
    peers = summary[summary["comparison"] == "peers"]
    blender = summary[summary["comparison"] != "peers"]
    if len(peers):
        out.append(f"| every peer (splines, FITPACK, Douglas-Peucker, evenly spaced knots), at equal floats "
                   f"| {len(peers)} | {int(peers['goal'].sum())} (at or below every peer) "
                   f"| {peers['rmse_ratio'].min():.2g}x to {peers['rmse_ratio'].max():.3g}x |")
    if len(blender):
        margin = float(blender["margin"].iloc[0])
        out.append(f"| Blender's Decimate, within Blender's floats | {len(blender)} | {int(blender['goal'].sum())} "
                   f"(at least {margin:g}x better) | {blender['rmse_ratio'].min():.3g}x to "
                   f"{blender['rmse_ratio'].max():.4g}x |")
    lost = peers[~peers["goal"].astype(bool)] if len(peers) else peers
    if len(lost):
        out.append("")
        out.append("Where a peer wins (its RMSE over DPPLA's below 1): " + "; ".join(
            f"{r.gesture} at {r.share:.0%} ({r.rmse_ratio:.2f}x)" for r in lost.itertuples()) + ".")
    return out


def glance(results: str = "results") -> str:
    """The README's at-a-glance block: the claims' table, the comparisons with the
    baselines (planned, and beyond the planned rates) and the compression table.

    Parameters
    ----------
    results : str
        The study's results folder.

    Returns
    -------
    str
        The block's lines (no markers); a line saying what is missing where a table is.
    """
    primary = _csv(os.path.join(results, "tables", "primary.csv"))
    lines = claims_table(primary) if primary is not None else ["- no `tables/primary.csv` yet (`make reproduce`)"]
    against = _csv(os.path.join(results, "tables", "comparisons.csv"))
    if against is not None and len(against):
        lines += [""] + baselines_line(read_back(against)) + beyond_line(
            _csv(os.path.join(results, "tables", "differences.csv")))
    comp = _csv(os.path.join(results, "tables", "compression_summary.csv"))
    if comp is not None and len(comp):
        lines += [""] + compression_table(comp)
    lines += [""] + (_lines(results, [("benchmarks/runs.csv", run_times)]) or ["- `make reproduce`: no run recorded yet."])
    return "\n".join(lines)


def _lines(results: str, sources: list[tuple[str, Callable[[pd.DataFrame], list[str]]]]) -> list[str]:
    out = []
    for rel, lines in sources:
        table = _csv(os.path.join(results, rel))
        if table is not None:
            out += lines(table)
    return out


#: the heading of the other commands' block in ``docs/summary.md``
OTHER_HEADING = "## Measured by other commands"
#: the heading of the at-a-glance tables in ``docs/summary.md``
GLANCE_HEADING = "## At a glance"


def build(results: str = "results") -> str:
    """``docs/summary.md``'s text: the study's summary with the lines of what ``make
    reproduce`` measured appended to its headline, then the block of what other
    commands measured.

    Parameters
    ----------
    results : str
        The study's results folder.

    Returns
    -------
    str
    """
    with open(os.path.join(results, "summary.md")) as fh:
        text = fh.read()
    extra = _lines(results, SOURCES)
    end = HEADLINE[1]
    if extra:
        text = text.replace(end, "\n".join(extra) + "\n" + end, 1)
    other = _lines(results, OTHER_SOURCES) or ["- none yet (see the commands in the README)"]
    head, rest = text.split("\n", 1) if text.startswith("# ") else ("", text)
    at_a_glance = f"{GLANCE_HEADING}\n\n{GLANCE_BEGIN}\n{glance(results)}\n{GLANCE_END}\n"
    text = f"{head}\n\n{at_a_glance}\n{rest.lstrip()}" if head else f"{at_a_glance}\n{rest}"
    return f"{text.rstrip()}\n\n{OTHER_HEADING}\n\n{OTHER_BEGIN}\n" + "\n".join(other) + f"\n{OTHER_END}\n"


def _between(text: str, begin: str, end: str, what: str) -> str:
    try:
        return text.split(begin, 1)[1].split(end, 1)[0].strip("\n")
    except IndexError:
        raise InputError(f"summary has no {what} markers; make it with "
                         "dppla_bench.study.reporting.readme.build") from None


def measured_section(summary: str) -> str:
    """The README's "Measured" block: the summary's headline between :data:`BEGIN` and :data:`END`.

    Parameters
    ----------
    summary : str
        ``docs/summary.md``'s text (:func:`build`).

    Returns
    -------
    str
        The block, markers included.

    Raises
    ------
    InputError
        If ``summary`` has no headline markers.
    """
    return f"{BEGIN}\n{_between(summary, HEADLINE[0], HEADLINE[1], 'headline')}\n{END}"


def glance_section(summary: str) -> str:
    """The README's at-a-glance block (the claims' and the compression tables), markers
    included, as in ``summary`` (``docs/summary.md``'s text, :func:`build`).

    Parameters
    ----------
    summary : str

    Returns
    -------
    str

    Raises
    ------
    InputError
        If ``summary`` has no at-a-glance markers.
    """
    return f"{GLANCE_BEGIN}\n{_between(summary, GLANCE_BEGIN, GLANCE_END, 'at-a-glance')}\n{GLANCE_END}"


def _other_section(summary: str) -> str:
    """The README's block of other commands' numbers, markers included, as in ``summary``
    (``docs/summary.md``'s text, :func:`build`); an :class:`InputError` if it has none."""
    return f"{OTHER_BEGIN}\n{_between(summary, OTHER_BEGIN, OTHER_END, 'other commands')}\n{OTHER_END}"


#: the README's generated blocks from the summary: (begin, end, the block from the summary)
#: (the long sentences of the measured and other-commands blocks stay in docs/summary.md)
BLOCKS = ((GLANCE_BEGIN, GLANCE_END, glance_section),)


def split_block(readme: str, begin: str = BEGIN, end: str = END) -> tuple[str, str]:
    """The text before ``begin`` and after ``end``.

    Parameters
    ----------
    readme : str
    begin, end : str
        The block's markers (default: the measured block's).

    Returns
    -------
    head, tail : str

    Raises
    ------
    InputError
        Unless there is exactly one such block.
    """
    if readme.count(begin) != 1 or readme.count(end) != 1 or readme.index(begin) > readme.index(end):
        raise InputError(f"README needs exactly one {begin!r} ... {end!r} block")
    head, rest = readme.split(begin, 1)
    return head, rest.split(end, 1)[1]


def update_readme(readme: str, summary: str) -> str:
    """``readme`` with its measured and other-commands blocks replaced from ``summary``.

    Parameters
    ----------
    readme, summary : str

    Returns
    -------
    str
        The new README text.

    Raises
    ------
    InputError
        If ``readme`` has not exactly one of each block, or ``summary`` lacks one.
    """
    for begin, end, block in BLOCKS:
        head, tail = split_block(readme, begin, end)
        readme = head + block(summary) + tail
    return readme


def check_readme(readme: str, summary: str) -> list[str]:
    """Differences between the README's generated blocks and the summary.

    Parameters
    ----------
    readme, summary : str

    Returns
    -------
    list of str
        Empty when in sync.

    Raises
    ------
    InputError
        As :func:`update_readme`.
    """
    diff = []
    for begin, end, block in BLOCKS:
        head, tail = split_block(readme, begin, end)
        have, want = readme[len(head): len(readme) - len(tail)].splitlines(), block(summary).splitlines()
        diff += [f"README: {a!r}\nsummary: {b!r}" for a, b in zip(have, want) if a != b]
        if len(have) != len(want):
            diff.append(f"README block {begin[:20]}... has {len(have)} lines, the summary's {len(want)}")
    return diff


def main(argv: list[str] | None = None) -> int:
    """Write ``docs/summary.md`` and regenerate the README's measured block.

    Parameters
    ----------
    argv : list of str or None
        ``[results folder]`` (default ``results``); None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status 0.
    """
    argv = sys.argv[1:] if argv is None else argv
    results = argv[0] if argv else "results"
    text = build(results)
    write_text("docs/summary.md", text)
    with open("README.md") as fh:
        readme = fh.read()
    write_text("README.md", update_readme(readme, text))
    print("README.md (the at-a-glance block) and docs/summary.md regenerated from", results,
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
