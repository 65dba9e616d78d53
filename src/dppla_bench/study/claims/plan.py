"""The analysis plan: each claim's reading, primary endpoint and domain, from the config.

The plan is the config's ``plan`` block, stated before the data (and printed at the
top of ``results/summary.md``). A claim's *threshold* is the paper's level less its
tolerance; its verdict is read off an interval (for the primary endpoint: the
corrected interval at the claim's worst rate), on the levels a referee uses:

- **reproduced**: the interval lies at or above the threshold (``at_least``), or
  within ``level +- tolerance`` (``band``);
- **exceeded**: a reproduced claim whose interval also clears the stated margin
  above the paper's level, ``level + tolerance`` (never for a correlation or a
  kappa whose ``level + tolerance`` is 1 or more; for ``band``: wholly above the band);
- **inconclusive**: the interval contains the threshold (the data cannot tell);
- **contradicted**: the interval lies wholly on the wrong side, below the threshold;
- **n/a**: the statistic cannot be computed (too few pairs, a degenerate truth).

A claim about every rate of a range holds when it holds at every rate: a unit or an
endpoint is reproduced (exceeded) when every rate is, contradicted when some rate is,
inconclusive otherwise. Beside the verdict the tables give the rates at which the
claim holds (its corrected lower bound clears the threshold), over the study's whole
grid of rates.

The domain counts a generator once: a family listed under ``domain.lengths`` (the
same generator at another length, e.g. ``reach_10k`` of ``reach``) is a *length
check* reported beside its sibling (scope ``length``), never a unit of the domain.

The recordings' roles are the recordings sheet's ``role`` column, never a config key
naming a recording: the workflow fills in the block's ``roles``
(:func:`dppla_bench.study.pipeline.config.complete`), ``{name: {"role", "reason",
"flags", ...}}``. A recording of role ``domain`` is a unit of the domain, ``control`` a
control, ``stress`` and ``other`` are judged outside the tallies (scope ``other``), and
``excluded`` is not run. The plan's ``flags`` (e.g. shorter than ``min_duration_s``, a
source rate below ``min_source_hz`` upsampled) flag a recording, stated before the data:
the summary says so, the recording keeps its role.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ...errors import InputError

#: the readings of a claim
READINGS = ("at_least", "band")
#: the statistics a claim's primary endpoint may use
STATISTICS = ("pearson", "drop", "kappa_w")
#: the verdicts, best first
VERDICTS = ("reproduced", "exceeded", "inconclusive", "contradicted", "n/a")
#: a recording's roles (the recordings sheet's ``role`` column)
ROLES = ("domain", "control", "stress", "other", "excluded")
#: the verdicts where the claim holds (its interval clears the threshold)
HOLDS = ("reproduced", "exceeded")


@dataclass(frozen=True)
class Claim:
    """One claim of the paper as the plan reads it.

    Attributes
    ----------
    id : str
        Its name in the tables.
    measure : str
        The correlation measure (``velocity``, ``acceleration``, ``curvature``) or
        the segmentation statistic.
    statistic : str
        What is judged (:data:`STATISTICS`): a Pearson r at every rate, the largest
        one-step drop of r starting at a rate of ``rates``, or the weighted kappa.
    paper, quote : str
        What the paper says, and its words for the level.
    reading : str
        :data:`READINGS`.
    level, tolerance : float
        The paper's level and the tolerance around it.
    rates : (float, float)
        First and last rate of the claim.
    """

    id: str
    measure: str
    statistic: str
    paper: str
    quote: str
    reading: str
    level: float
    tolerance: float
    rates: tuple[float, float]

    @property
    def threshold(self) -> float:
        """The least value that reproduces the claim."""
        return self.level - self.tolerance

    @property
    def above(self) -> float:
        """The value beyond which the claim is exceeded."""
        return self.level + self.tolerance

    def describe(self) -> str:
        """The reading in words, e.g. ``r >= 0.85 at every rate 0.50-0.70``.

        Returns
        -------
        str
        """
        what = {"pearson": "r", "drop": "one-step drop of r", "kappa_w": "weighted kappa"}[self.statistic]
        where = (f"from a rate in {self.rates[0]:.2f}-{self.rates[1]:.2f}" if self.statistic == "drop"
                 else f"at rate {self.rates[0]:.2f}" if self.rates[0] == self.rates[1]
                 else f"at every rate {self.rates[0]:.2f}-{self.rates[1]:.2f}")
        if self.reading == "band":
            return f"{what} in [{self.threshold:.2f}, {self.above:.2f}] {where}"
        return f"{what} >= {self.threshold:.2f} {where}"

    def verdict(self, low: float, high: float) -> str:
        """The verdict of one interval (e.g. the bounds at one rate).

        Parameters
        ----------
        low, high : float
            The interval (NaN: n/a).

        Returns
        -------
        str
            One of :data:`VERDICTS`: contradicted when ``high`` is below the
            threshold, inconclusive when the interval contains it (or, for a band,
            straddles an edge of the band), reproduced or exceeded when it clears it.
        """
        if not (np.isfinite(low) and np.isfinite(high)):
            return "n/a"
        if high < self.threshold:
            return "contradicted"
        if low < self.threshold:
            return "inconclusive"
        if self.tolerance > 0 and low >= self.above and self.above < _CEILING.get(self.statistic, np.inf):
            return "exceeded"
        if self.reading == "band" and high > self.above:
            return "inconclusive"
        return "reproduced"

    def combine(self, per_rate: list[str]) -> str:
        """The verdict of a claim over several rates from the verdict at each.

        The claim holds at every rate or it does not (an intersection-union test):
        n/a if any rate is n/a, exceeded if every rate exceeds, reproduced if every
        rate reproduces or exceeds, contradicted if any rate is contradicted,
        inconclusive otherwise.

        Parameters
        ----------
        per_rate : list of str
            :data:`VERDICTS`, one per rate.

        Returns
        -------
        str
        """
        if not per_rate or "n/a" in per_rate:
            return "n/a"
        if all(v == "exceeded" for v in per_rate):
            return "exceeded"
        if all(v in HOLDS for v in per_rate):
            return "reproduced"
        return "contradicted" if "contradicted" in per_rate else "inconclusive"


#: a correlation or a kappa cannot exceed 1: a level + tolerance at or above it is never "exceeded"
_CEILING = {"pearson": 1.0, "kappa_w": 1.0}


@dataclass(frozen=True)
class Plan:
    """The whole analysis plan.

    Attributes
    ----------
    claims : dict
        ``{id: Claim}``, in the config's order.
    alpha : float
        Two-sided family-wise level: each one-sided test is at ``alpha / 2``.
    correction : {"holm", "bh", "none"}
        Across the primary endpoints, and separately within each family of comparisons
        (see ``comparison_rates``).
    reference : str
        The primary reference (``estimated``); ``exact`` is reported beside.
    min_pairs : int
        A correlation of fewer pairs is n/a.
    min_reference_sd : float
        A reference whose spread at the targets is below this is degenerate: n/a.
    baselines : tuple of str
        The methods the exact method is compared with (paired).
    families, recordings : tuple of str
        The domain: the synthetic families (their names) and the recordings of role ``domain``.
    lengths : dict
        ``{family: sibling}``: a family that is a length check of a family of the
        domain (the same generator at another length), reported beside it.
    controls : tuple of str
        Control families (own table).
    roles : dict
        ``{recording: {"role", "reason", "flags", ...}}``, from the sheet (the block's ``roles``).
    flags : dict
        The rules that flag a recording (``min_duration_s``, ``min_source_hz``).
    applications_rate : float
        The one rate of the application comparisons.
    comparison_rates : tuple of float
        The rates at which each correlation is compared with the baselines, one row
        per (statistic, baseline, rate). The comparisons' families, each corrected on
        its own: per domain (the domain's units; the controls', apart), one family per
        rate (its correlations and, at ``applications_rate``, the applications) and
        one over the claims' rates (each correlation averaged over its claim's rates).
    segmentation, synthesis : tuple of str
        The application statistics compared with the baselines.
    not_compared : dict
        ``{statistic: (baseline, ...)}``: application statistics that are no test of the
        exact method against these baselines (left out of the comparisons and their
        families; the plan's lines say so).
    """

    claims: dict[str, Claim]
    alpha: float
    correction: str
    reference: str
    min_pairs: int
    min_reference_sd: float
    baselines: tuple[str, ...]
    families: tuple[str, ...]
    recordings: tuple[str, ...]
    controls: tuple[str, ...]
    applications_rate: float
    segmentation: tuple[str, ...]
    synthesis: tuple[str, ...]
    comparison_rates: tuple[float, ...] = ()
    lengths: Mapping[str, str] = field(default_factory=dict)
    roles: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    flags: Mapping[str, float] = field(default_factory=dict)
    not_compared: Mapping[str, tuple[str, ...]] = field(default_factory=dict)

    def role(self, name: str) -> str | None:
        """A recording's role (:data:`ROLES`), or None if the plan does not know it."""
        r = self.roles.get(name)
        return None if r is None else r["role"]

    def scope(self, name: str, source: str) -> str:
        """Where a unit's verdicts go: ``domain`` (the paper's tallies), ``length`` (a length
        check of a family of the domain), ``control`` or ``other``.

        Parameters
        ----------
        name : str
            The unit's name (a family's name without its noise level, or the recording's).
        source : {"synthetic", "recorded"}

        Returns
        -------
        str
        """
        if source != "synthetic":
            role = self.role(name)
            return {"domain": "domain", "control": "control"}.get(role or "", "other")
        if name in self.controls:
            return "control"
        if name in self.lengths:
            return "length"
        return "domain" if name in self.families else "other"

    def levels(self) -> dict[str, tuple[float, float, float, float]]:
        """The paper's level of each correlation measure, its rates and the threshold tested.

        Returns
        -------
        dict
            ``{measure: (r, first rate, last rate, threshold)}``: the figures draw the
            threshold the verdict tests (the paper's level less the tolerance) and the
            paper's level beside it.
        """
        return {c.measure: (c.level, *c.rates, c.threshold) for c in self.claims.values()
                if c.statistic == "pearson"}


def load_plan(block: Mapping[str, Any]) -> Plan:
    """The plan of the config's ``plan`` block.

    Parameters
    ----------
    block : mapping
        The validated block (see ``workflow/schemas/config.schema.yaml``).

    Returns
    -------
    Plan

    Raises
    ------
    InputError
        If a claim's reading or statistic is unknown, its rates are reversed, or a
        length check's sibling is not a family of the domain.
    """
    claims = {}
    for cid, c in block["claims"].items():
        if c["reading"] not in READINGS or c["statistic"] not in STATISTICS:
            raise InputError(f"plan.claims.{cid}: reading must be one of {READINGS} and statistic one of "
                             f"{STATISTICS}; got {c['reading']!r}, {c['statistic']!r}")
        lo, hi = (float(r) for r in c["rates"])
        if lo > hi:
            raise InputError(f"plan.claims.{cid}.rates: {lo} > {hi}")
        claims[cid] = Claim(id=cid, measure=c["measure"], statistic=c["statistic"], paper=c["paper"],
                            quote=c["quote"], reading=c["reading"], level=float(c["level"]),
                            tolerance=float(c["tolerance"]), rates=(lo, hi))
    dom, app = block["domain"], block["applications"]
    comparison_rates = tuple(round(float(r), 4) for r in block.get("comparison_rates") or ())
    if any(not 0 < r < 1 for r in comparison_rates):
        raise InputError(f"plan.comparison_rates: every rate must be in (0, 1); got {list(comparison_rates)}")
    lengths = dict(dom.get("lengths") or {})
    roles = {n: dict(r) for n, r in (block.get("roles") or {}).items()}
    for n, r in roles.items():
        if r.get("role") not in ROLES:
            raise InputError(f"plan.roles.{n}: role {r.get('role')!r} is not one of {ROLES}")
    for fam, sibling in lengths.items():
        if sibling not in dom["families"] or fam in dom["families"]:
            raise InputError(f"plan.domain.lengths.{fam}: {sibling!r} must be a family of the domain and "
                             f"{fam!r} not one")
    not_compared = {str(k): tuple(v) for k, v in (app.get("not_compared") or {}).items()}
    for stat, bases in not_compared.items():
        if stat not in (*app["segmentation"], *app["synthesis"]):
            raise InputError(f"plan.applications.not_compared.{stat}: not an application statistic of the plan "
                             f"({', '.join((*app['segmentation'], *app['synthesis']))})")
        unknown = [b for b in bases if b not in block["baselines"]]
        if unknown:
            raise InputError(f"plan.applications.not_compared.{stat}: {', '.join(unknown)} not among "
                             f"plan.baselines ({', '.join(block['baselines'])})")
    return Plan(claims=claims, alpha=float(block["alpha"]), correction=block["correction"],
                reference=block["reference"], min_pairs=int(block["min_pairs"]),
                min_reference_sd=float(block["min_reference_sd"]), baselines=tuple(block["baselines"]),
                families=tuple(dom["families"]),
                recordings=tuple(n for n, r in roles.items() if r["role"] == "domain"),
                controls=tuple(block["controls"]), applications_rate=float(app["rate"]),
                comparison_rates=comparison_rates,
                segmentation=tuple(app["segmentation"]), synthesis=tuple(app["synthesis"]), lengths=lengths,
                roles=roles, flags=dict(block.get("flags") or {}), not_compared=not_compared)
