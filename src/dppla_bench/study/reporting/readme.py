"""The README's generated blocks: what `make reproduce` measured, what other commands
measured, and the methods table.

The methods table is built from the method specs (:func:`methods_table`, between
:data:`METHODS_BEGIN` and :data:`METHODS_END`).

``python -m dppla_bench.study.reporting.readme`` (``make readme``) builds ``docs/summary.md`` from
``results/summary.md`` (the study's headline, written by the workflow) and the tables
``make reproduce`` writes (:data:`SOURCES`: its wall time in ``results/benchmarks/runs.csv``,
the compression verdicts in ``results/tables/compression_summary.csv``), then rewrites the README's "Measured" block between
:data:`BEGIN` and :data:`END` from it (:func:`update_readme`). Numbers from other
commands (sweeps, the SLURM test, the corpus, the engine benchmark; :data:`OTHER_SOURCES`)
go to a block of their own (:data:`OTHER_BEGIN` ... :data:`OTHER_END`), each line naming
the command and the machine recorded beside the numbers
(:func:`dppla_bench.utils.machine`). Every README block is written here. A test checks
that the README and ``docs/summary.md`` agree.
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
from .summary import HEADLINE

#: the markers of the README's measured block
BEGIN = "<!-- measured:begin (generated from results/summary.md; do not edit) -->"
END = "<!-- measured:end -->"
OTHER_BEGIN = "<!-- other:begin (generated from results/benchmarks/ by `make readme`; do not edit) -->"
OTHER_END = "<!-- other:end -->"
METHODS_BEGIN = "<!-- methods:begin (generated from the method specs by `make readme`; do not edit) -->"
METHODS_END = "<!-- methods:end -->"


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
    """The README's methods table, one row per registered method, from its spec.

    Returns
    -------
    str
        The table between :data:`METHODS_BEGIN` and :data:`METHODS_END` (markers included).
    """
    yes = {True: "yes", False: "no"}
    rows = [METHODS_BEGIN, "| method | kind | options (default) | needs `fs` | n = 100000 | smooth keys "
            "| what it is |", "|---|---|---|---|---|---|---|"]
    for name, s in methods.SPECS.items():
        opts = ", ".join(f"`{k}={v!r}`" for k, v in s.defaults().items()) or "none"
        rows.append(f"| `{name}` | {s.kind} | {opts} | {yes['fs' in s.study_inputs]} | {yes[s.scales_to_100k]} "
                    f"| {yes[s.smooth]} | {s.summary} |")
    return "\n".join(rows + [METHODS_END])


def update_methods(readme: str) -> str:
    """``readme`` with its methods table regenerated from the specs.

    Parameters
    ----------
    readme : str
        The README's text, with one methods block.

    Returns
    -------
    str
        The new README text.
    """
    head, tail = split_block(readme, METHODS_BEGIN, METHODS_END)
    return head + methods_table() + tail


def _lines(results: str, sources: list[tuple[str, Callable[[pd.DataFrame], list[str]]]]) -> list[str]:
    out = []
    for rel, lines in sources:
        table = _csv(os.path.join(results, rel))
        if table is not None:
            out += lines(table)
    return out


#: the heading of the other commands' block in ``docs/summary.md``
OTHER_HEADING = "## Measured by other commands"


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


def _other_section(summary: str) -> str:
    """The README's block of other commands' numbers, markers included, as in ``summary``
    (``docs/summary.md``'s text, :func:`build`); an :class:`InputError` if it has none."""
    return f"{OTHER_BEGIN}\n{_between(summary, OTHER_BEGIN, OTHER_END, 'other commands')}\n{OTHER_END}"


#: the README's generated blocks from the summary: (begin, end, the block from the summary)
BLOCKS = ((BEGIN, END, measured_section), (OTHER_BEGIN, OTHER_END, _other_section))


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
    write_text("README.md", update_methods(update_readme(readme, text)))
    print("README.md (measured blocks, methods table) and docs/summary.md regenerated from", results,
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
