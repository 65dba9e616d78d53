"""Target-selection methods, one per module, each with ``select`` and ``SPEC``.

``select(Xc, n_targets, **options)`` takes a validated, mean-centred float64
``(n, d)`` array and returns sorted int64 sample indices, exactly ``n_targets``
of them, both end-points included; ``SPEC`` (a :class:`~.base.MethodSpec`) says
what the method is. Adding a method is one module and one line of
:data:`REGISTRY`: every table, figure, schema block and benchmark that compares
methods is derived from :data:`SPECS`.
"""

from __future__ import annotations

from importlib import import_module

from .base import MethodSpec

#: the method modules, in the order of every table (one line per method)
REGISTRY: tuple[str, ...] = (
    "dppla",
    "dppla_window",
    "dppla_reduced",
    "dppla_nested",
    "curvature_extrema",
    "douglas_peucker",
    "uniform",
)


def _load(names: tuple[str, ...]) -> dict[str, MethodSpec]:
    specs = {}
    for module in names:
        spec = import_module(f"{__name__}.{module}").SPEC
        if spec.name != module or spec.name in specs:
            raise RuntimeError(f"method module {module!r} declares SPEC.name={spec.name!r} (a bug)")
        specs[spec.name] = spec
    return specs


#: name -> spec of every registered method
SPECS: dict[str, MethodSpec] = _load(REGISTRY)


def names(kind: str | None = None, *, scales_to_100k: bool | None = None) -> list[str]:
    """Registered method names, in registry order, optionally of one kind or scaling trait.

    Parameters
    ----------
    kind : {"exact", "relaxed", "baseline"}, optional
        Only the methods of this :attr:`~.base.MethodSpec.kind`.
    scales_to_100k : bool, optional
        Only the methods with (True) or without (False) this trait.

    Returns
    -------
    list of str
        The names, in the order of :data:`REGISTRY`.
    """
    return [name for name, s in SPECS.items() if (kind is None or s.kind == kind)
            and (scales_to_100k is None or s.scales_to_100k == scales_to_100k)]


def schema() -> dict[str, dict]:
    """The config schema's ``methods`` properties: one block per method, from its spec.

    Returns
    -------
    dict
        Method name -> its JSON Schema block (:meth:`~.base.MethodSpec.schema`).
    """
    return {name: spec.schema() for name, spec in SPECS.items()}
