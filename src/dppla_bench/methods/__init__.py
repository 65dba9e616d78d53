"""Target-selection methods, one per module, each with ``select`` and ``SPEC``.

``select(Xc, n_targets, **options)`` takes a validated, mean-centred float64
``(n, d)`` array and returns sorted int64 sample indices, exactly ``n_targets``
of them, both end-points included; ``SPEC`` (a :class:`~.base.MethodSpec`) says
what the method is. Adding a method is one module and one line of
:data:`REGISTRY`: every table, figure, schema block and benchmark that compares
methods is derived from :data:`SPECS`.

Besides the methods: :mod:`.costs` (the segment costs by curve name, the dual
bound), :func:`exact_method` and :func:`warm_up`.
"""

from __future__ import annotations

from importlib import import_module

import numpy as np

from ..utils import renamed_keywords
from . import _engine
from ._engine import TooLarge, fewest_within
from .base import MethodSpec
from .costs import cost_args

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


@renamed_keywords(kind="role")
def names(role: str | None = None, *, scales_to_100k: bool | None = None) -> list[str]:
    """Registered method names, in registry order, optionally of one role or scaling trait.

    Parameters
    ----------
    role : {"exact", "relaxed", "baseline"}, optional
        Only the methods of this :attr:`~.base.MethodSpec.role`.
    scales_to_100k : bool, optional
        Only the methods with (True) or without (False) this trait.

    Returns
    -------
    list of str
        The names, in the order of :data:`REGISTRY`.
    """
    return [name for name, s in SPECS.items() if (role is None or s.role == role)
            and (scales_to_100k is None or s.scales_to_100k == scales_to_100k)]


def schema() -> dict[str, dict]:
    """The config schema's ``methods`` properties: one block per method, from its spec.

    Returns
    -------
    dict
        Method name -> its JSON Schema block (:meth:`~.base.MethodSpec.schema`).
    """
    return {name: spec.schema() for name, spec in SPECS.items()}


def exact_method() -> str:
    """The name of the registered exact method: the one spec of role ``"exact"``.

    What "the exact method" means everywhere (the default method, the certified
    error bound, the study's reference), so that no layer names it literally.

    Returns
    -------
    str
        Its name in :data:`SPECS`.

    Raises
    ------
    RuntimeError
        If the registry holds no exact method or several (a bug).
    """
    exact = names("exact")
    if len(exact) != 1:
        raise RuntimeError(f"the registry must hold exactly one exact method; it holds {exact} (a bug)")
    return exact[0]


def warm_up() -> None:
    """Compile (or load from numba's disk cache) every kernel the methods run.

    Each registered method runs once on a small random walk with its defaults and
    once more with each boolean option switched (the exact method unpruned: the
    plain DP); then the pruned engine and the dual bound run directly (the exact
    method takes the plain DP on a problem this small). The kernels take the curve's
    code as a value, so this compiles the Bezier and Hermite costs too. Call it
    before timing anything, so that no compile is timed.
    """
    X = np.cumsum(np.random.default_rng(0).normal(size=(300, 3)), axis=0)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    for spec in SPECS.values():
        spec.select(Xc, 40)
        for name, default in spec.defaults().items():
            if isinstance(default, bool):
                spec.select(Xc, 40, **{name: not default})
    args = cost_args(Xc)
    _engine.solve(args, 40, len(Xc))
    _engine.dual_bound(args, 40, len(Xc))


#: the kernels every selection of the exact method runs: where they are on disk, so is the
#: rest (the package clears the caches all together when a kernel source changes)
CACHE_PROBES = (("exact", "layered_dp"), ("lagrange", "forward"), ("lagrange", "extend_set"),
                ("sparse", "sparse_layered"), ("relaxed", "adjust_count"))


def kernels_cached() -> bool | None:
    """Whether the methods' kernels have compiled copies in numba's disk cache.

    False on a first run (a fresh install, or after a kernel's source changed): the
    first selection then compiles them (about 30 s, once); a command line can say so
    before it starts. None when numba's cache cannot be inspected (its internals moved).
    Looks at the kernels of :data:`CACHE_PROBES` (the helpers inlined into them have
    no cache of their own).

    Returns
    -------
    bool or None
    """
    import os

    try:
        for module, name in CACHE_PROBES:
            kernel = getattr(import_module(f"{__name__}._kernels.{module}"), name)
            index = kernel._cache._cache_file._index_path
            if not os.path.exists(index):
                return False
    except AttributeError:
        return None
    return True
