#import "../template.typ": *

// The claim's value at `key`.
#let cv(id, key) = v("claims." + id + "." + key)

// What each claim says and where its evidence is drawn: prose without numbers (the
// numbers and the verdict come from values.json). A claim of primary.csv not listed here
// gets its subsection all the same, with its generated sentences.
#let prose = (
  velocity: [The paper reports that $V_"Tg"$ follows the instantaneous speed at every rate.
    @fig-domain (top row) pools $r$ of $log V_"Tg"$ against $log v$ over the domain at every
    rate, with each baseline beside it; @fig-units (top) gives every unit.],
  acceleration: [For the acceleration the paper gives a level over the lower rates.
    @fig-domain (middle row) pools $r$ of $A_"Tg"$ against $a_t$ over the domain;
    @fig-units (middle) gives every unit.],
  acceleration_drop: [The abrupt fall is judged on the largest one-step drop of the
    acceleration correlation starting at a rate of the claim's window (@fig-domain, middle
    row).],
  curvature: [@fig-domain (bottom row) pools $r$ of $log K_"Tg"$ against $log kappa$;
    @fig-units (bottom) gives every unit. Because $K_"Tg"$ also reflects the density of the
    targets, and so the speed, @fig-geometry compares the partial correlation given
    $log v$ with that of uniformly spaced samples.],
  segmentation: [The paper reads the phases of a gesture from the
    #v("plan.n_levels")-level coding of $v kappa$ and of $V_"Tg" K_"Tg"$ at the targets
    (@fig-segmentation); the claim is judged on the linearly weighted kappa of the two
    codings at rate #v("plan.applications_rate").],
)

= Results <sec-results>

Each subsection states a claim, its primary endpoint and verdict, how its units fare one
by one, how exact DPPLA compares with the baselines on the claim's statistic, and whether
the verdict survives the sensitivity sweeps. @fig-verdicts gathers the primary endpoints
and the comparisons; @fig-domain draws the correlations pooled over the domain and
@fig-units those of every unit.

#study-figure("verdicts", [The verdicts. Left: each claim's primary endpoint, its statistic
  pooled over the domain's units at the claim's worst rate (dot), with its 95% $t$ interval
  over units (thick) and the interval corrected across the claims (thin), and the verdict.
  Right: exact DPPLA's advantage over each baseline (positive favours DPPLA), the paired
  difference pooled over the domain, one interval per rate (light to dark:
  #v("comparisons.rates"); an application at its one rate), each corrected within its
  rate's family of comparisons.]) <fig-verdicts>

#study-figure("domain", [Figure 3 of the paper over the domain (#v("study.n_domain") units
  of 3-D end-points). Left: for each measure, the correlation of exact DPPLA (black) and of
  each baseline against the compression rate, pooled over the domain's units (band: 95%
  $t$ interval over units), the threshold the verdict tests dashed red and the paper's level
  dotted grey, the claim's verdict in the title.
  Right: the paired difference $r$(DPPLA) $-$ $r$(baseline) on the same bootstrap windows
  (band: 95%).]) <fig-domain>

#figure-pair(
  ("units", [Every unit's correlation for exact DPPLA against the compression
  rate (rows: velocity, tangential acceleration, curvature): synthetic families (left; line:
  the mean over seeds, band: the range over seeds) and recordings (right; band: the
  bootstrap 95% interval), against the estimated instantaneous measures; dashed red: the
  threshold tested, dotted grey: the paper's level, over the rates of its claim. Controls and other dimensions
  included.], "fig-units"),
  ("geometry", [Geometry beyond speed: $r$ of $log K_"Tg"$ and $log kappa$, plain
  (left) and partial, given $log v$ (right), for exact DPPLA (solid) and uniform sampling
  (dashed), against the estimated (top) and the exact (bottom) curvature, per synthetic
  family. Bands: the range over seeds.], "fig-geometry"),
)

// the units' and the comparisons' tables are long: they continue in the next column (the
// header repeated) rather than overflow
#show figure.where(kind: table): set block(breakable: true)

#for id in v("claim_ids") {
  heading(level: 2, cv(id, "title"))
  [*Verdict: #verdict(cv(id, "verdict")).* ]
  {
    show regex("\b(reproduced|exceeded|inconclusive|contradicted)\b"): it => verdict(it.text)
    [#cv(id, "sentence") ]
  }
  if id in prose { prose.at(id) }
  parbreak()
  [Unit by unit, the #cv(id, "domain_phrase") of the domain are #cv(id, "tally")\; their
    values at their worst rates range over #cv(id, "units_range").]
  if cv(id, "tally_exact") != "" [ Against the exact derivatives, the
    #cv(id, "exact_phrase") are #cv(id, "tally_exact").]
  [ #ref(label("tab-" + id)) lists the units.]
  if cv(id, "comparisons") != "" [ #cv(id, "comparisons")]
  if cv(id, "sensitivity") != "" [ #cv(id, "sensitivity")]
  if id == "acceleration_drop" and available("breakpoints") [ Over all rates, the
    acceleration $r$ of exact DPPLA #v("breakpoints.fall"), and the largest one-step drop
    anywhere ranges over #v("breakpoints.drop") over the gestures.]
  [#figure(
    csv-table(cv(id, "table"), columns: (1.05fr, 1fr, 1fr), unit-cols: (1, 2), size: 6.5pt),
    caption: [#cv(id, "title"), unit by unit: the verdict of the reading (#cv(id, "reading"))
      at the unit's worst rate, with its value and 95% interval (a recording: moving-block
      bootstrap; a family: $t$ interval over its seeds), against the
      #v("plan.reference") instantaneous measures and, for the synthetic families, the exact
      ones. Uncorrected: the tallies describe, the primary endpoint decides.],
  )#label("tab-" + id)]
}

== Against the baselines

Each correlation is compared at the rates #v("comparisons.rates") and averaged over its
claim's rates, the applications at #v("plan.applications_rate"); the #v("plan.correction")
correction runs within each of the #v("comparisons.families") families (one per rate, one
over the claims' rates). Over the domain's #v("comparisons.n") comparisons
(@tab-comparisons), exact DPPLA is better in #v("comparisons.better"), a baseline is better
in #v("comparisons.worse"), there is no difference in #v("comparisons.no_difference") and
#v("comparisons.na") cannot be tested (fewer than two units).
#if v("comparisons.baseline_wins").len() > 0 [ A baseline wins on
  #v("comparisons.baseline_wins").join("; ").]
#if v("comparisons.dppla_wins").len() > 0 [ Exact DPPLA wins on
  #v("comparisons.dppla_wins").join("; ").]
On the controls' units, corrected as families of their own, #v("comparisons.controls_tested")
of #v("comparisons.controls_n") comparisons can be tested: exact DPPLA is better in
#v("comparisons.controls_better") and a baseline in #v("comparisons.controls_worse").
#if v("comparisons.controls_losses").len() > 0 [ A baseline wins on
  #v("comparisons.controls_losses").join("; ").]

#figure(
  csv-table(v("files.comparisons"), columns: (1.32fr, 0.66fr, 0.34fr, 1.45fr, 0.6fr, 0.88fr), size: 6.3pt),
  caption: [Exact DPPLA against each baseline, per statistic and rate: the paired
    difference (positive favours DPPLA; for an error, the baseline's less DPPLA's) per unit
    (a correlation: on the same bootstrap windows of each gesture, at one rate or averaged
    over the claim's rates; an application: by gesture, no windows), pooled over the
    units with its $t$ interval and $p$ value #v("plan.correction")-corrected within its
    family (one per rate, one over the claims' rates). The domain first, then the
    controls' tested rows, corrected apart. n/a: fewer than two units.],
) <tab-comparisons>

#if available("sensitivity") [
  == Sensitivity of the verdicts

  The primary endpoints were recomputed on the domain's gestures at every value of the
  #v("sensitivity.sweeps") sweeps (@tab-sensitivity). #v("sensitivity.sentence")

  #figure(
    csv-table(v("files.sensitivity"), size: 6.5pt),
    caption: [The primary verdict of each claim at each value of the sensitivity sweeps
      (R: reproduced, E: exceeded, I: inconclusive, C: contradicted; a star marks a verdict that differs
      from the study's, first row). Each value is one recomputation of every primary
      endpoint; the uncertainty is that of the endpoints themselves.],
  ) <tab-sensitivity>
]

#if available("regime") [
  == The recordings' regime

  The paper keys sequences of about 10000 frames at 120 Hz; no public copy of a take that
  long could be had, so the study's #v("regime.n") recordings (@tab-regime) are shorter, and
  #v("regime.n_long") of them are long enough to be
  cut into windows of 10, 20 and 40 s, which says whether a recording's length moves a
  statistic or only narrows its interval:
  #for s in v("regime.lines") [
    - #s
  ]

  #figure(
    csv-table(v("files.regime"), size: 6.8pt),
    caption: [Each recording's role (the recordings sheet's), its length at the study's
      rate, its source rate, its median stroke and the flags of the plan's rules.],
  ) <tab-regime>
]

#if available("timescale") [
  == The breakpoint as a time-scale law

  If the fall of the acceleration correlation is set by the motion's time scale, the
  breakpoint should sit at one gap between targets measured in strokes, whatever the stroke
  duration and the sampling rate. On #v("timescale.n") reaches of #v("timescale.strokes")
  s strokes at #v("timescale.rates_hz") Hz (@tab-timescale), with rates up to
  #v("timescale.last_rate"), the breakpoint is the first rate from which $r$ stays more than
  #v("timescale.delta") below its plateau; #v("timescale.censored") of the #v("timescale.n")
  reaches never fall by the last rate (censored) and are left out of the statistic. Over the
  #v("timescale.uncensored") others the mean target gap at the breakpoint is
  #v("timescale.gap_mean") strokes, with a coefficient of variation of #v("timescale.gap_cv")
  (in seconds #v("timescale.gap_s_cv"), in samples #v("timescale.gap_samples_cv")), against a
  mean rate of #v("timescale.rate_mean") (CV #v("timescale.rate_cv")): in strokes the
  breakpoint #v("timescale.outcome") (the criterion: CV at most #v("timescale.max_cv")).

  #figure(
    csv-table(v("files.timescale"), size: 6.8pt),
    caption: [The acceleration breakpoint of synthetic reaches per stroke duration and
      sampling rate: the first rate from which $r$ stays below its plateau by the margin, and
      the mean gap between targets there over the stroke's duration (the range over seeds;
      "censored": $r$ has not fallen by the last rate).],
  ) <tab-timescale>
]
