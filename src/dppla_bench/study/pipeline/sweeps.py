"""Parameter sweeps as first-class runs of the study.

A sweep file (``config/sweeps/<name>.yaml``) names one or two config keys and their
values::

    description: Low-pass cut-off of the preprocessing.
    parameters:
      filter.cutoff_hz: [6.0, 8.0, 10.0, 12.0, 14.0]

or, where a value is a whole block, named presets::

    parameters:
      differentiation:
        savgol-0.2s: {method: savgol, params: {window_s: 0.2, polyorder: 3}}
        spline: {method: spline, params: {}}

Each combination of values is one run of the study under
``results/sweeps/<name>/<key>~<value>[/<key2>~<value2>]`` (Snakemake's
``Paramspace`` naming; presets use their name). Work that does not depend on the
swept keys is done once and shared (see :func:`owner`).
"""

from __future__ import annotations

import itertools
import json
import os
import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import jsonschema
import pandas as pd
import yaml

from ...errors import InputError
from . import config as cfgs

NAME = re.compile(r"^[A-Za-z0-9_-]+$")
LABEL = re.compile(r"^[A-Za-z0-9_.+-]+$")
#: keys a sweep cannot change: they fix the workflow's outputs, not a value
FIXED = {"methods": "sweep one method's option instead, e.g. methods.dppla_window.w", "sweep": "",
         "synthetic": "", "recordings": ""}


def label(value: Any) -> str:
    """Path text of a swept value, as ``Paramspace`` writes it.

    Parameters
    ----------
    value : object

    Returns
    -------
    str
    """
    return str(value)


def load_sweep(path: str | os.PathLike, schema: Mapping[str, Any], base: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Read and check a sweep file; return its runs.

    Parameters
    ----------
    path : str or path-like
        The sweep file.
    schema : mapping
        The config's JSON Schema.
    base : mapping
        The validated config the sweep starts from.

    Returns
    -------
    list of dict
        One per combination, in file order: ``{"path": "<key>~<v>/...",
        "values": {key: value}, "labels": {key: label}, "config": dict}``.

    Raises
    ------
    InputError
        Naming the file and what is wrong: an unknown key (with the closest valid
        one), a fixed key, an empty or malformed list, a value the schema rejects.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        folder = os.path.dirname(path) or "."
        known = sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml")) if os.path.isdir(folder) else []
        raise InputError(f"sweep file {path} not found; shipped sweeps: {', '.join(known) or 'none'}")
    with open(path) as fh:
        spec = yaml.safe_load(fh) or {}
    where = f"sweep {path}"
    if not isinstance(spec, dict) or set(spec) - {"description", "parameters"}:
        raise InputError(f"{where}: expected the keys 'description' and 'parameters'")
    params = spec.get("parameters")
    if not isinstance(params, dict) or not 1 <= len(params) <= 2:
        raise InputError(f"{where}: 'parameters' must map one or two config keys to their values")
    axes = []
    for key, values in params.items():
        if key in FIXED:
            raise InputError(f"{where}: {key!r} cannot be swept {FIXED.get(key, '')}".rstrip())
        try:
            sub = cfgs.subschema(schema, str(key))
        except InputError as exc:
            raise InputError(f"{where}: {exc}") from None
        axes.append([(key, *choice) for choice in _choices(where, key, values, sub)])
    runs = []
    for combo in itertools.product(*axes):
        conf = dict(base)
        for key, lab, value in combo:
            conf = cfgs.with_value(conf, key, value)
        try:
            jsonschema.validate(conf, schema)
        except jsonschema.ValidationError as exc:
            bad = ", ".join(f"{k}={lab}" for k, lab, _ in combo)
            raise InputError(f"{where}: {bad} is not a valid config: {exc.message}") from None
        runs.append({
            "path": "/".join(f"{k}~{lab}" for k, lab, _ in combo),
            "values": {k: v for k, _, v in combo},
            "labels": {k: lab for k, lab, _ in combo},
            "config": conf,
        })
    return runs


def _choices(where: str, key: str, values: Any, sub: Mapping[str, Any]) -> list[tuple[str, Any]]:
    if isinstance(values, dict):  # presets: name -> value
        pairs = [(str(k), v) for k, v in values.items()]
    elif isinstance(values, list):
        pairs = [(label(cfgs.coerce(v, sub)), cfgs.coerce(v, sub)) for v in values]
    else:
        raise InputError(f"{where}: {key!r} needs a list of values (or a mapping of named presets)")
    if not pairs:
        raise InputError(f"{where}: {key!r} has no values")
    for lab, value in pairs:
        if not LABEL.match(lab):
            raise InputError(f"{where}: {key!r}: {lab!r} cannot name a folder; give it a preset name")
        try:
            jsonschema.validate(value, sub)
        except jsonschema.ValidationError as exc:
            raise InputError(f"{where}: {key}={lab} is rejected by the schema: {exc.message}") from None
    labels = [lab for lab, _ in pairs]
    if len(set(labels)) != len(labels):
        raise InputError(f"{where}: {key!r} lists a value twice")
    return pairs


def owner(runs: Sequence[str], run: str, signature: Callable[[str], Any]) -> str:
    """The first run whose ``signature`` equals that of ``run``.

    ``signature(run)`` returns everything a stage's job receives in that run (its
    params and the signatures of the stages it reads: see
    :meth:`dppla_bench.study.pipeline.runs.Runs.signature`). A job is run once, by that
    first run, and read by every run that agrees with it: a sweep over a
    correlation-only key shares the gestures and targets of its first value.

    Parameters
    ----------
    runs : sequence of str
        The run paths, in order.
    run : str
        One of ``runs``.
    signature : callable
        ``signature(run)``, JSON-serialisable.

    Returns
    -------
    str
    """
    def text(r):
        return json.dumps(signature(r), sort_keys=True, default=str)

    mine = text(run)
    return next(r for r in runs if text(r) == mine)


def summary(tables: Mapping[str, pd.DataFrame], values: Mapping[str, Mapping[str, Any]],
            families: Mapping[str, str] | None = None) -> pd.DataFrame:
    """One table of every run's correlations, the swept keys as first columns.

    Parameters
    ----------
    tables : mapping
        ``{run path: correlations table}``.
    values : mapping
        ``{run path: {key: label}}``.
    families : mapping, optional
        ``{gesture id: family}``: the ``family`` column then names the family
        without its noise level (the same in every value of a noise sweep), after
        the swept keys and the gesture.

    Returns
    -------
    pandas.DataFrame
    """
    parts = []
    for run, df in tables.items():
        df = df.copy()
        for i, (key, lab) in enumerate(values[run].items()):
            df.insert(i, key, lab)
        parts.append(df)
    table = pd.concat(parts, ignore_index=True)
    if families is not None:
        table = table.drop(columns=["family"], errors="ignore")
        table.insert(len(next(iter(values.values()))) + 1, "family", table["gesture"].map(families))
    return table
