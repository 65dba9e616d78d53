"""The study's configuration: values from the command line, dotted keys, checks.

The workflow validates its config against ``workflow/schemas/config.schema.yaml``
(a JSON Schema) completed by :func:`load_schema` with the blocks derived from the
method specs; these helpers work on that schema as a plain dict, so they are
tested without Snakemake.
"""

from __future__ import annotations

import copy
import difflib
import math
import os
from collections.abc import Iterator, Mapping
from typing import Any

import jsonschema
import yaml

from ... import methods
from ...compression.rate_distortion import SCHEMES
from ...errors import InputError
from . import sheet

_SCALARS = {"integer", "number", "boolean", "null"}


def load_schema(path: str | os.PathLike) -> dict[str, Any]:
    """The config's JSON Schema: the file, with the ``methods`` block's properties
    (one per registered method, :meth:`~dppla_bench.methods.base.MethodSpec.schema`)
    and the method names of ``synthesis.methods`` filled in from the specs, and the
    scheme names of ``rate_distortion`` from the scheme registry
    (:data:`dppla_bench.compression.rate_distortion.SCHEMES`).

    Parameters
    ----------
    path : str or path-like
        The schema file, ``workflow/schemas/config.schema.yaml``.

    Returns
    -------
    dict
        The complete JSON Schema.
    """
    with open(path) as fh:
        schema = yaml.safe_load(fh)
    props = schema["properties"]
    props["methods"].update(additionalProperties=False, properties=methods.schema())
    props["synthesis"]["properties"]["methods"]["items"]["enum"] = list(methods.SPECS)
    for key in ("schemes", "skeleton_schemes"):
        props["rate_distortion"]["properties"][key]["items"]["enum"] = list(SCHEMES)
    return schema


def validate(config: dict[str, Any], schema: Mapping[str, Any]) -> None:
    """Validate ``config`` in place, filling in the schema's defaults (as
    ``snakemake.utils.validate`` does).

    Parameters
    ----------
    config : dict
        The config, completed in place.
    schema : mapping
        The JSON Schema (from :func:`load_schema`).

    Raises
    ------
    InputError
        On a violation, naming the dotted key.
    """
    base = jsonschema.validators.validator_for(schema)
    check_properties = base.VALIDATORS["properties"]

    def properties(validator, props, instance, sub):
        if isinstance(instance, dict):
            for key, p in props.items():
                if "default" in p:
                    instance.setdefault(key, copy.deepcopy(p["default"]))
        yield from check_properties(validator, props, instance, sub)

    filling = jsonschema.validators.extend(base, {"properties": properties})
    try:
        filling(schema).validate(config)
    except jsonschema.ValidationError as exc:
        where = ".".join(map(str, exc.absolute_path)) or "the config"
        raise InputError(f"config: {where}: {exc.message}") from None


def _types(schema: Mapping[str, Any]) -> set[str]:
    t = schema.get("type", [])
    return {t} if isinstance(t, str) else set(t)


def coerce(value: Any, schema: Mapping[str, Any]) -> Any:
    """Turn the strings of a command-line value into the types the schema asks for.

    ``snakemake --config 'bootstrap={"n_resamples": 500}'`` parses nested values
    with YAML's base loader, so ``500`` arrives as the string ``"500"``. Where the
    schema expects a number, integer, boolean or null and gets a string, the
    string is read as YAML; anything else is left for validation to judge.

    Parameters
    ----------
    value : object
        A config value (nested dicts and lists allowed).
    schema : mapping
        The JSON Schema of that value.

    Returns
    -------
    object
        A copy of ``value`` with such strings converted.
    """
    if isinstance(value, dict):
        props = schema.get("properties", {})
        return {k: coerce(v, props.get(k, {})) for k, v in value.items()}
    if isinstance(value, list):
        items = schema.get("items", {})
        return [coerce(v, items) for v in value]
    if isinstance(value, str) and _types(schema) & _SCALARS and "string" not in _types(schema):
        try:
            parsed = yaml.safe_load(value)
        except yaml.YAMLError:
            return value
        return parsed if not isinstance(parsed, (dict, list, str)) else value
    return value


def keys(schema: Mapping[str, Any], prefix: str = "") -> Iterator[str]:
    """Every dotted key the schema defines (objects and their properties).

    Parameters
    ----------
    schema : mapping
        A JSON Schema.
    prefix : str
        Put before every key (with a dot).

    Yields
    ------
    str
    """
    for name, sub in schema.get("properties", {}).items():
        key = f"{prefix}{name}"
        yield key
        if "properties" in sub:
            yield from keys(sub, key + ".")


def subschema(schema: Mapping[str, Any], key: str) -> Mapping[str, Any]:
    """The schema of a dotted key (``filter.cutoff_hz``).

    Parameters
    ----------
    schema : mapping
    key : str

    Returns
    -------
    mapping
        The property's schema.

    Raises
    ------
    InputError
        If the key is unknown (naming the closest valid one).
    """
    node = schema
    for part in key.split("."):
        props = node.get("properties", {})
        if part not in props:
            raise InputError(f"unknown config key {key!r}{closest(key, schema)}")
        node = props[part]
    return node


def closest(key: str, schema: Mapping[str, Any]) -> str:
    """``"; did you mean 'x'?"`` for the nearest valid key, or ``""``.

    Parameters
    ----------
    key : str
    schema : mapping

    Returns
    -------
    str
    """
    match = difflib.get_close_matches(key, list(keys(schema)), n=1, cutoff=0.5)
    return f"; did you mean {match[0]!r}?" if match else ""


def get(config: Mapping[str, Any], key: str) -> Any:
    """The value at a dotted key.

    Parameters
    ----------
    config : mapping
    key : str

    Returns
    -------
    object
    """
    node: Any = config
    for part in key.split("."):
        node = node[part]
    return node


def with_value(config: Mapping[str, Any], key: str, value: Any) -> dict[str, Any]:
    """A deep copy of ``config`` with the dotted ``key`` set to ``value``.

    Parameters
    ----------
    config : mapping
    key : str
    value : object

    Returns
    -------
    dict
    """
    out = copy.deepcopy(dict(config))
    node = out
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = copy.deepcopy(value)
    return out


def recording_rows(config: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Every recording of a run, excluded ones too: the rows of ``recordings_sheet``, then
    the config's ``recordings`` list (role domain, compressed, no whole posture).

    Parameters
    ----------
    config : mapping
        A validated config.

    Returns
    -------
    list of dict
        ``{"name", "entry", "where", "role", "compress", "skeleton", "reason", "rate", "n_frames"}``:
        the entry (:func:`dppla_bench.study.pipeline.sheet.entry`), where it is stated, the sheet's
        role columns, and the source rate and frames used when known (None otherwise).

    Raises
    ------
    InputError
        If the sheet is missing or invalid (naming its line, recording and column),
        or a name is both in the sheet and in the list.
    """
    path = config.get("recordings_sheet")
    out = []
    for r in sheet.read_sheet(path) if path else []:
        n = r["stretch"][1] - r["stretch"][0] if r["stretch"] else r["frames"]
        out.append({"name": r["name"], "entry": sheet.entry(r), "where": f"{path}, line {r['line']}",
                    **{c: r[c] for c in ("role", "compress", "skeleton", "reason", "rate")}, "n_frames": n})
    where = {r["name"]: r["where"] for r in out}
    for k, e in enumerate(config.get("recordings", [])):
        if e["name"] in where:
            raise InputError(f"recordings[{k}] ({e['name']}): the name is also on {where[e['name']]} "
                             "(recordings_sheet); names must be unique")
        where[e["name"]] = f"recordings[{k}]"
        out.append({"name": e["name"], "entry": dict(e), "where": f"recordings[{k}]", **sheet.DEFAULTS,
                    "reason": None, "rate": None, "n_frames": None})
    return out


def recordings(config: Mapping[str, Any]) -> list[dict[str, Any]]:
    """A run's recording entries: those of :func:`recording_rows` whose role is not ``excluded``.

    Parameters
    ----------
    config : mapping
        A validated config.

    Returns
    -------
    list of dict
        The entries, as :func:`dppla_bench.study.science.gestures.gesture_entries` takes them.

    Raises
    ------
    InputError
        As :func:`recording_rows`.
    """
    return [r["entry"] for r in recording_rows(config) if r["role"] != "excluded"]


#: the plan's rules that flag a recording, stated before the data (``plan.flags``)
FLAG_RULES = {"min_duration_s": 10.0, "min_source_hz": 60.0}


def recording_flags(rate: float | None, n_frames: int | None, fs: float,
                    rules: Mapping[str, float] | None = None) -> list[str]:
    """The plan's flags of one recording, from its sheet's rate and frames (before the data).

    Parameters
    ----------
    rate : float or None
        The source rate (Hz), as recorded.
    n_frames : int or None
        The frames used (its stretch's, else the file's).
    fs : float
        The study's rate (a source below it is upsampled).
    rules : mapping, optional
        ``min_duration_s``, ``min_source_hz`` (default :data:`FLAG_RULES`).

    Returns
    -------
    list of str
        Empty when none applies.

    Examples
    --------
    >>> recording_flags(30.0, 240, 120.0)
    ['shorter than 10 s (8 s)', 'source rate 30 Hz below 60 Hz, upsampled to 120 Hz']
    """
    rules = {**FLAG_RULES, **(rules or {})}
    if not rate or not n_frames:
        return ["rate or frames not in the sheet: length and rate not checked"]
    out = []
    duration = n_frames / rate
    if duration < rules["min_duration_s"]:
        out.append(f"shorter than {rules['min_duration_s']:g} s ({duration:.3g} s)")
    if rate < rules["min_source_hz"]:
        out.append(f"source rate {rate:g} Hz below {rules['min_source_hz']:g} Hz, upsampled to {fs:g} Hz")
    return out


def roles(config: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """Each recording's role in the plan, from the sheet (the plan's ``roles``, filled in by :func:`complete`).

    Parameters
    ----------
    config : mapping
        A validated config.

    Returns
    -------
    dict
        ``{name: {"role", "reason", "compress", "skeleton", "rate", "duration_s", "flags"}}`` in
        the sheet's order; ``compress`` and ``skeleton`` as booleans; ``flags`` the plan's rules
        that apply (:func:`recording_flags` with ``plan.flags``).
    """
    rules = (config.get("plan") or {}).get("flags") or {}
    fs = float(config["fs"])
    out = {}
    for r in recording_rows(config):
        duration = r["n_frames"] / r["rate"] if r["rate"] and r["n_frames"] else None
        out[r["name"]] = {"role": r["role"], "reason": r["reason"] or "", "compress": r["compress"] == "yes",
                          "skeleton": r["skeleton"] == "yes", "rate": r["rate"], "duration_s": duration,
                          "flags": recording_flags(r["rate"], r["n_frames"], fs, rules)}
    return out


def complete(config: dict[str, Any]) -> dict[str, Any]:
    """Fill in the plan's ``roles`` from the recordings sheet (:func:`roles`), in place.

    The plan's domain of recordings is the sheet's ``role`` column: no config key names a
    recording. A run's config, once completed, carries them to every job that reads the plan.

    Parameters
    ----------
    config : dict
        A validated config (its ``plan`` block is replaced by a copy).

    Returns
    -------
    dict
        ``config``.
    """
    config["plan"] = {**config["plan"], "roles": roles(config)}
    return config


def compressed_recordings(config: Mapping[str, Any]) -> list[str]:
    """The recordings whose end-point enters the rate-distortion study (the sheet's ``compress``).

    Parameters
    ----------
    config : mapping
        A validated config.

    Returns
    -------
    list of str
    """
    return [r["name"] for r in recording_rows(config) if r["role"] != "excluded" and r["compress"] == "yes"]


def skeleton_recordings(config: Mapping[str, Any]) -> list[str]:
    """The recordings compressed as whole postures: ``rate_distortion.skeletons`` if set, else the
    sheet's ``skeleton`` column.

    Parameters
    ----------
    config : mapping
        A validated config.

    Returns
    -------
    list of str
    """
    chosen = (config.get("rate_distortion") or {}).get("skeletons")
    if chosen is not None:
        return list(chosen)
    return [r["name"] for r in recording_rows(config) if r["role"] != "excluded" and r["skeleton"] == "yes"]


def resampled_length(n_frames: int, rate: float, fs: float) -> int:
    """Samples of ``n_frames`` recorded at ``rate`` Hz once resampled to ``fs`` Hz
    (as :func:`dppla_bench.signals.preprocess.resample`).

    Parameters
    ----------
    n_frames : int
    rate, fs : float

    Returns
    -------
    int
    """
    if rate == fs:
        return int(n_frames)
    return int((n_frames - 1) / rate * fs + 1e-9) + 1


def gesture_lengths(config: Mapping[str, Any]) -> list[tuple[str, int, str]]:
    """The gestures whose length is known before any job runs: synthetic ones, and the
    sheet's recordings with a ``rate`` and a ``frames`` or ``stretch`` (those of the
    config's list have no rate).

    Parameters
    ----------
    config : mapping
        The run's config, validated.

    Returns
    -------
    list of tuple
        ``(gesture, samples at fs, the keys that set it)``.

    Raises
    ------
    InputError
        If a sheet row's stretch ends after its frames.
    """
    fs = float(config["fs"])
    out = [(s["name"], int(s["n_samples"]), f"synthetic[{k}].n_samples")
           for k, s in enumerate(config["synthetic"])]
    path = config.get("recordings_sheet")
    for r in sheet.read_sheet(path) if path else []:
        if r["role"] == "excluded":
            continue
        where = f"{path}, line {r['line']} ({r['name']})"
        if r["stretch"] and r["frames"] and r["stretch"][1] > r["frames"]:
            raise InputError(f"{where}, column stretch: {r['stretch'][0]}:{r['stretch'][1]} ends after the "
                             f"file's {r['frames']} frames (column frames)")
        n = r["stretch"][1] - r["stretch"][0] if r["stretch"] else r["frames"]
        if n and r["rate"]:
            cols = "stretch" if r["stretch"] else "frames"
            out.append((r["name"], resampled_length(n, r["rate"], fs), f"{where}, columns {cols} and rate"))
    return out


def _check_files(config: Mapping[str, Any]) -> None:
    path, data = config.get("recordings_sheet"), config["data_dir"]
    rows = sheet.read_sheet(path) if path else []
    named = [(f"{path}, line {r['line']} ({r['name']}), column file", r["file"]) for r in rows
             if r["role"] != "excluded"]
    named += [(f"recordings[{k}].file ({e['name']})", e["file"]) for k, e in enumerate(config["recordings"])]
    for where, file in named:
        if not os.path.isfile(os.path.join(data, file)):
            raise InputError(f"{where}: {os.path.join(data, file)} not found (data_dir={data})")


def _check_signal(config: Mapping[str, Any]) -> None:
    """The filter below Nyquist; the rates, and the bootstrap block, within the shortest gesture."""
    fs, cutoff = float(config["fs"]), float(config["filter"]["cutoff_hz"])
    if not cutoff < fs / 2:
        raise InputError(f"filter.cutoff_hz={cutoff:g} must be below half of fs={fs:g} "
                         f"(the Nyquist frequency, {fs / 2:g} Hz)")
    lengths = gesture_lengths(config)
    if not lengths:
        return
    name, n, keys = min(lengths, key=lambda t: t[1])
    rate = max(config["rates"])
    shortest = f"the shortest gesture, {name} ({n} samples at fs={fs:g} Hz: {keys})"
    if round((1 - rate) * n) < 3:
        most = math.floor((1 - 2.5 / n) * 1000) / 1000
        raise InputError(f"rates: {rate:g} leaves {round((1 - rate) * n)} targets, round((1 - rate) n), for "
                         f"{shortest}; at least 3 are needed: rates up to {most:g} only, or longer gestures")
    boot = config["bootstrap"]
    if not boot.get("n_resamples"):
        return
    if "block_s" in boot:  # a block in seconds, against the gesture's duration
        if not boot["block_s"] < n / fs:
            raise InputError(f"bootstrap.block_s={boot['block_s']:g} must be shorter than {shortest}, "
                             f"{n / fs:.3g} s")
    elif "block" in boot:  # a block in targets, against the fewest targets of the shortest gesture
        m = max(3, round((1 - rate) * n))
        if not boot["block"] < m:
            raise InputError(f"bootstrap.block={boot['block']} targets must be fewer than the {m} targets of "
                             f"{shortest} at the highest of rates, {rate:g}")


def check_study(config: Mapping[str, Any]) -> None:
    """Cross-key checks the schema cannot express, made before any job runs.

    The synthesis and figure rates among ``rates``; the recordings sheet valid
    and every recording's file in ``data_dir``; ``filter.cutoff_hz`` below half of
    ``fs``; the highest of ``rates`` leaving at least 3 targets for the shortest
    gesture (:func:`gesture_lengths`); the bootstrap block (``bootstrap.block_s``
    seconds if set, else ``bootstrap.block`` targets) shorter than that gesture.

    Parameters
    ----------
    config : mapping
        The validated config.

    Raises
    ------
    InputError
        Naming the keys that disagree (a sheet's line and column).
    """
    syn = config["synthesis"]
    missing = set(syn["methods"]) - set(config["methods"])
    if missing:
        raise InputError(f"synthesis.methods {sorted(missing)} are not in methods")
    missing = set(syn["rates"]) - set(config["rates"])
    if missing:
        raise InputError(f"synthesis.rates {sorted(missing)} are not in rates")
    rate = config["figures"]["rate"]
    if rate not in config["rates"]:
        raise InputError(f"figures.rate={rate} is not one of rates={config['rates']}")
    if rate not in syn["rates"]:
        raise InputError(f"figures.rate={rate} must be one of synthesis.rates")
    recs = recording_rows(config)
    known = {r["name"] for r in recs if r["role"] != "excluded"}
    rd = config.get("rate_distortion") or {}
    named = sorted(set(rd.get("gestures") or []) & {r["name"] for r in recs})
    if named:
        raise InputError(f"rate_distortion.gestures: {', '.join(named)} are recordings; the sheet's compress "
                         "column chooses the recordings compressed (the key lists synthetic families)")
    missing = [n for n in skeleton_recordings(config) if n not in known]
    if missing:
        raise InputError(f"rate_distortion.skeletons: {', '.join(map(repr, missing))} is not a recording of the "
                         f"config; known: {', '.join(sorted(known)) or 'none'} (or leave the key unset: the "
                         "sheet's skeleton column)")
    _check_files(config)
    _check_signal(config)
