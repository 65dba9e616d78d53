"""Helpers shared by the DP-based methods."""

import numpy as np

from .._kernels.costs import KINDS, LINEAR, empty_derivatives, prefix, seg_cost
from .._kernels.relaxed import adjust_count, penalized_dp
from ..errors import InputError


def cost_args(Xc, kind=LINEAR, V=None):
    """The ``(kind, Xc, S, V)`` arguments of every cost kernel (see ``_kernels.costs``).

    ``V`` (per-sample derivatives, ``(n, d)``) is used by the kinds that need it only.
    """
    if isinstance(kind, bool) or not isinstance(kind, (int, np.integer)) or int(kind) not in KINDS:
        raise InputError(f"kind must be one of the segment-cost kinds {KINDS}; got {kind!r}")
    n, d = Xc.shape
    if V is None:
        V = empty_derivatives(d)
    else:
        V = np.ascontiguousarray(V, dtype=np.float64)
        if V.shape != (n, d) or not np.all(np.isfinite(V)):
            raise InputError(f"V must be a finite ({n}, {d}) array of derivatives; got shape {V.shape}")
    return int(kind), Xc, prefix(int(kind), Xc), V


def sums(Xc, kind=LINEAR):
    """Prefix array used by every segment cost."""
    return prefix(kind, Xc)


def check_int_option(value, name, minimum):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise InputError(f"{name} must be an integer >= {minimum}; got {value!r}")
    return int(value)


def check_float_option(value, name, minimum, inclusive=False):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number; got {value!r}") from None
    if not np.isfinite(v) or v < minimum or (v == minimum and not inclusive):
        op = ">=" if inclusive else ">"
        raise InputError(f"{name} must be finite and {op} {minimum}; got {value!r}")
    return v


def penalized_search(Xc, S, cand, n_segments, max_span, max_iter=100, known=None):
    """Tune the penalty of the single-layer DP so that it uses ``n_segments``.

    The Lagrangian dual ``g(lam) = min_k (E_k + lam * k) - lam * n_segments`` is
    concave and piecewise linear in ``lam``; it is maximised by intersecting the
    lines of the best solutions found on either side of ``n_segments`` (one DP per
    evaluation), which ends in a few evaluations. With ``max_span`` covering every
    candidate and ``cand`` all samples, ``g`` is a lower bound on the error of the
    best approximation with exactly ``n_segments`` segments.

    ``known`` is an optional ``(error, n_segments)`` of a known solution: each DP
    then skips the segments that cannot beat it (exactly, see ``penalized_dp``).

    Returns ``(bound, solution, n_evaluations)``: the best ``g`` found and the
    solution whose segment count is closest to ``n_segments``.
    """
    kind = LINEAR
    V = empty_derivatives(Xc.shape[1])
    slack = 1e-10 * float((Xc * Xc).sum()) + 1e-300  # the rounding level of the prefix sums

    def dp(lam):
        if known is None:
            return penalized_dp(kind, Xc, S, V, cand, lam, max_span)
        ub = known[0] + lam * known[1]
        return penalized_dp(kind, Xc, S, V, cand, lam, max_span, ub * (1 + 1e-6) - lam + slack)

    bound0 = 0.0  # g(0) = 0 is always a bound
    if known is None:
        sol_a, err_a, _ = dp(0.0)
        big = 2.0 * seg_cost(kind, Xc, S, V, int(cand[0]), int(cand[-1])) + 1.0
        sol_b, err_b, _ = dp(big)
        evals = 2
    else:
        # bracket the optimal penalty geometrically from the known solution's mean
        # segment cost, where the pruning is strong (a huge penalty prunes nothing)
        lam = max(known[0], 1e-300) / max(n_segments, 1)
        sol, err, val = dp(lam)
        evals = 1
        sol_a = sol_b = None
        for _ in range(200):
            bound0 = max(bound0, val - lam * n_segments)
            if len(sol) - 1 == n_segments:
                return err, sol, evals
            if len(sol) - 1 > n_segments:
                sol_a, err_a = sol, err
                if sol_b is not None:
                    break
                lam *= 4.0
            else:
                sol_b, err_b = sol, err
                if sol_a is not None:
                    break
                lam /= 4.0
            sol, err, val = dp(lam)
            evals += 1
        else:  # no bracket (e.g. every segment costs 0): the dual is flat
            best = sol_a if sol_a is not None else sol_b
            return bound0, best, evals
    k_a, k_b = len(sol_a) - 1, len(sol_b) - 1  # many, few segments
    if k_a <= n_segments:
        return err_a, sol_a, evals
    if k_b >= n_segments:
        return err_b, sol_b, evals
    best = sol_a if k_a - n_segments <= n_segments - k_b else sol_b
    bound = bound0
    for _ in range(max_iter):
        lam = (err_b - err_a) / (k_a - k_b)
        sol, err, val = dp(lam)
        evals += 1
        k = len(sol) - 1
        bound = max(bound, val - lam * n_segments)
        if abs(k - n_segments) < abs(len(best) - 1 - n_segments):
            best = sol
        if k == n_segments:
            return err, sol, evals
        line = err_a + lam * k_a
        if val >= line - 1e-12 * abs(line):
            break  # no solution below both lines: lam maximises the dual
        if k > n_segments:
            sol_a, err_a, k_a = sol, err, k
        else:
            sol_b, err_b, k_b = sol, err, k
    return bound, best, evals


def to_exact_count(Xc, S, targets, n_targets):
    """Remove or insert targets greedily to reach exactly ``n_targets``."""
    return adjust_count(LINEAR, Xc, S, empty_derivatives(Xc.shape[1]), np.ascontiguousarray(targets, np.int64), n_targets)
