"""What a selection method declares about itself: its spec.

Every method module defines ``SPEC = MethodSpec(...)`` beside its ``select``:
the name, the options (a frozen dataclass whose fields carry a default, a type,
bounds and a description) and traits. Everything that lists or configures
methods is derived from the specs: the registry (:mod:`dppla_bench.methods`),
the config schema's ``methods`` block (:meth:`MethodSpec.schema`), the README's
methods table, the benchmark's size lists, the report and the figures' styles.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from ..errors import InputError
from ..signals.validation import check_choice, check_integer, check_number, check_type
from ..utils import warn_renamed

Role = Literal["exact", "relaxed", "baseline"]
_JSON = {int: "integer", float: "number", bool: "boolean", str: "string", dict: "object"}


def option(default: Any, description: str, *, minimum: float | None = None, exclusive_minimum: float | None = None,
           maximum: float | None = None, choices: tuple | None = None) -> Any:
    """A field of a method's options dataclass: default, description and bounds.

    Parameters
    ----------
    default : int, float, bool, str or dict
        The default; its type is the option's type (a dict default is copied per instance).
    description : str
        One line for the config schema.
    minimum, exclusive_minimum, maximum : float, optional
        Bounds of a numeric option.
    choices : tuple, optional
        The allowed values of a string option.

    Returns
    -------
    dataclasses.Field
        The field, its description and bounds in its ``metadata``.
    """
    meta = {"description": description, "minimum": minimum, "exclusive_minimum": exclusive_minimum,
            "maximum": maximum, "choices": choices}
    if isinstance(default, dict):
        return dataclasses.field(default_factory=lambda: dict(default), metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


@dataclass(frozen=True)
class NoOptions:
    """A method without options."""


@dataclass(frozen=True)
class MethodSpec:
    """A target-selection method and what it is.

    Attributes
    ----------
    name : str
        Its name in :data:`dppla_bench.METHODS`, the config and every table.
    select : callable
        ``select(Xc, n_targets, **options) -> int64 targets`` on a validated,
        mean-centred ``(n, d)`` array.
    summary : str
        One line for the README's table and the config schema.
    role : {"exact", "relaxed", "baseline"}
        Its role in the study: the exact optimum, a faster near-optimal DPPLA, or a
        comparison method.
    options : type
        A frozen dataclass of the options the config may set (see :func:`option`).
    study_inputs : tuple of str
        Values the study passes besides the options (e.g. ``("fs", "differentiation")``).
    scales_to_100k : bool
        Fast enough to run at n = 100000 in the engine benchmark.
    smooth : bool
        Its ``select`` also takes a ``curve`` (a name of
        :data:`dppla_bench.methods.costs.CURVES`) and derivatives ``V``, and minimises
        that curve's segment cost: it can choose targets for a smooth (Bezier or Hermite)
        curve. ``curve`` and ``V`` are inputs, not options.
    """

    name: str
    select: Callable[..., np.ndarray]
    summary: str
    role: Role
    options: type = NoOptions
    study_inputs: tuple[str, ...] = ()
    scales_to_100k: bool = True
    smooth: bool = False

    @property
    def kind(self) -> str:
        """The old name of :attr:`role` (deprecated)."""
        warn_renamed("MethodSpec.kind", "MethodSpec.role")
        return self.role

    def defaults(self) -> dict[str, Any]:
        """The options' defaults."""
        return dataclasses.asdict(self.options())

    def check(self, options: Mapping[str, Any]) -> dict[str, Any]:
        """Options checked against their types and bounds (unknown names raise)."""
        known = {f.name: f for f in dataclasses.fields(self.options)}
        out = {}
        for key, value in options.items():
            if key in self.study_inputs:
                out[key] = value
                continue
            if key not in known:
                raise InputError(f"method {self.name!r} has no option {key!r}; its options: "
                                 f"{', '.join(known) or 'none'}")
            out[key] = _checked(self.name, known[key], value)
        return out

    def schema(self) -> dict[str, Any]:
        """The JSON Schema of the method's block in the config.

        The block defaults to ``{}`` (its options' defaults filled in): every
        registered method runs in the study, the config only sets options."""
        props = {}
        for f in dataclasses.fields(self.options):
            m = f.metadata
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
            p = {"type": _JSON[type(default)], "description": m["description"], "default": default}
            for key, name in (("minimum", "minimum"), ("exclusive_minimum", "exclusiveMinimum"),
                              ("maximum", "maximum")):
                if m[key] is not None:
                    p[name] = m[key]
            if m["choices"]:
                p["enum"] = list(m["choices"])
            props[f.name] = p
        return {"type": "object", "description": self.summary, "default": {}, "additionalProperties": False,
                "properties": props}


def _checked(method: str, f: dataclasses.Field, value: Any) -> Any:
    """One option's value checked against its field (type, bounds, choices)."""
    m = f.metadata
    default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    typ = type(default)
    name = f"{method}: {f.name}"
    if typ is int:
        return check_integer(value, name, minimum=m["minimum"], maximum=m["maximum"])
    if typ is float:
        return check_number(value, name, minimum=m["minimum"], exclusive_minimum=m["exclusive_minimum"],
                            maximum=m["maximum"])
    check_type(value, name, typ)
    return check_choice(value, name, m["choices"]) if m["choices"] else value
