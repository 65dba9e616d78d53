#import "../template.typ": *

= Methods <sec-methods>

== Gestures

The study has #v("plan.n_families") synthetic gesture families (#v("plan.families_all"))
and #v("plan.n_recordings") motion-capture recordings (#v("plan.recordings_all")),
#v("study.n_gestures") gestures in all. Each family is generated at #v("plan.seeds") seeds
of #v("plan.n_samples") samples, with #v("plan.noise") mm of measurement noise, exact first
and second derivatives and known stroke boundaries: minimum-jerk reaches through via-points
with pauses @flash-hogan; the same paths at constant speed within each stroke, a control in
which speed carries no geometry; drawings that vary shape, size and tempo between strokes
under the two-thirds power law @lacquaniti-power-law, and their constant-speed control; a
pose (position and orientation) and the positions of several joints at once. The
recordings are read from C3D, TRC and BVH files, the wrist or hand expressed in the
shoulder frame. Every gesture is resampled to #v("plan.fs") Hz, gaps are filled by cubic
interpolation, and a zero-phase Butterworth low-pass of order #v("plan.order") with a
cut-off at #v("plan.cutoff") Hz is applied; targets and instantaneous kinematics are both
computed on the filtered signal.

A synthetic family is one _unit_ of the analysis (its seeds are replicates), and so is each
recording. The claims are judged on the _domain_ the paper speaks of, 3-D arm and hand
end-points: the families #v("plan.families") and the recordings #v("plan.recordings") of
the plan (in this study: #v("study.domain_families") and #v("study.domain_recordings")).
A generator counts once: a family that is the same generator at another length
(#v("plan.lengths")) is a length check reported beside its sibling, not a unit of the
domain; the primary endpoints are also recomputed on the recordings only, the synthetic
families only, without each unit in turn and with each length check in place of its
sibling (`tables/secondary.csv`). The constant-speed controls (#v("plan.controls")), the
6-D and 9-D families and any other unit get verdicts of their own but never enter the
paper's tallies.

== DPPLA, its variants and the baselines

For a trajectory $X in RR^(n times d)$ and a budget of $M$ targets $n_0 = 0 < n_1 < dots.c <
n_(M-1) = n - 1$, DPPLA minimises
$ E = sum_t norm(X(t) - hat(X)(t))^2, $
where $hat(X)$ interpolates linearly in time between consecutive targets. The exact
dynamic programme $delta(m, i) = min_(j < i) delta(m-1, j) + e(j, i)$ costs $O(M n^2)$
with $O(d)$ segment costs from prefix sums. The compression rate is $rho = 1 - M / n$.
Relaxed variants trade optimality for speed, each reporting its error ratio to the exact
optimum: a window capping segment lengths @perez-vidal, a reduced search in a corridor
around a reference solution @kolesnikov-franti, and nested approximations
@marteau-menier. Baselines pick the same number of samples: the largest maxima of the
instantaneous curvature (the paper's reference method), Douglas-Peucker
@douglas-peucker with its tolerance bisected to exactly $M$ points, and uniform
sub-sampling, the control. The study runs #v("plan.n_methods") methods
(#v("plan.methods")) at #v("plan.n_rates") compression rates (#v("plan.rates"));
@fig-methods compares them and @fig-targets shows the targets on one gesture.

#study-figure("targets", [Targets of exact DPPLA on #raw(v("figures.targets.gesture")) at
  compression rate #v("plan.figure_rate"): the filtered trajectory (grey), its
  piecewise-linear approximation through the targets (blue) and the targets (red), in 3-D
  (left) and in the x-y plane (right). Positions in metres; one deterministic selection, so
  no uncertainty is drawn.]) <fig-targets>

#study-figure("methods", [Methods compared on every gesture, against the estimated
  instantaneous measures. Left: each method's interpolation error over that of exact
  DPPLA, less one (0: the optimum). Right: each correlation against the compression rate,
  synthetic gestures (top) and recordings (bottom); dotted red: the paper's levels.
  Medians over gestures only; the spread and the intervals are in @fig-domain and
  @fig-units.]) <fig-methods>

== Measures

Instantaneous speed $v = norm(dot(X))$, tangential acceleration $a_t = dot(X) dot
dot.double(X) \/ norm(dot(X))$ and curvature $kappa = sqrt(norm(dot(X))^2
norm(dot.double(X))^2 - (dot(X) dot dot.double(X))^2) \/ norm(dot(X))^3$ (defined in any
dimension) come from derivatives estimated by #v("plan.differentiation")#if available("differentiation") [,
the candidate with the least error against the exact derivatives of the synthetic
gestures (@tab-differentiation)]. At an interior target $i$, with $t_i = n_i \/ f_s$ and
$D_i = norm(X(n_(i+1)) - X(n_i))$,
$ V_"Tg" (i) = norm(X(n_(i+1)) - X(n_(i-1))) / (t_(i+1) - t_(i-1)), quad
  K_"Tg" (i) = 2 / (D_(i-1) + D_i), $
and $A_"Tg"$ is the central difference of $V_"Tg"$ over the same times (the variant of
$K_"Tg"$ used: #v("plan.target_curvature")). Per gesture, method and rate, the study
correlates $log V_"Tg"$ with $log v$, $A_"Tg"$ with $a_t$ (signed, no log) and $log K_"Tg"$
with $log kappa$, all sampled at the targets, by Pearson's $r$, with a moving-block
bootstrap interval over windows of #v("plan.bootstrap_block") s
(#v("plan.bootstrap_n") resamples, level #v("plan.level")), the same windows for every
method so that exact DPPLA minus a baseline is a paired difference. Because $K_"Tg"$ mixes
target density with speed, the partial correlation of $log K_"Tg"$ and $log kappa$ given
$log v$ is reported beside the plain one. @fig-zscored shows the signals being correlated.

#study-figure("zscored", [Z-scored logarithms of the target-based (black) and instantaneous
  (red) velocity (top) and curvature (bottom) against time, for
  #raw(v("figures.zscored.gesture")) at compression rate #v("plan.figure_rate") (the
  paper's figure 2). Each signal is centred and scaled over the whole gesture; no
  uncertainty is drawn.]) <fig-zscored>

#if available("differentiation") [
  #figure(
    csv-table(v("files.differentiation"), columns: (2.3fr, 0.8fr, 1.1fr, 1fr, 0.9fr), size: 6.8pt),
    caption: [Differentiation candidates against the exact derivatives of the
      #v("differentiation.n_gestures") synthetic gestures: relative RMS error of the speed
      and of the tangential acceleration, median absolute error of $log kappa$ (medians
      over gestures), and the candidate's effective cut-off frequency (the low-pass is at
      #v("differentiation.filter_cutoff") Hz). The study uses the candidate marked chosen.
      Each error is a deterministic function of the gesture: no interval.],
  ) <tab-differentiation>
]

== Analysis plan and statistics <sec-plan>

The plan is the config's `plan` block, stated before any data and printed with the
study's summary; @tab-plan lists each claim's reading. A claim is judged on its _primary
endpoint_: its statistic (Pearson's $r$ at each rate of the claim, the largest one-step
drop of $r$ from a rate of its window, or the weighted kappa) pooled over the domain's
units, a family counting once (its seeds averaged on Fisher's $z$), with a $t$ interval
over units on Fisher's $z$ for correlations. At each rate the one-sided test asks whether
the statistic lies above the reading's threshold (the paper's level less the tolerance);
the claim's $p$ is the largest over its rates and its value the one at that, the _worst_,
rate. The #v("plan.n_claims") claims' $p$ values are corrected together
(#v("plan.correction"), family-wise $alpha$ = #v("plan.alpha"), each one-sided test at
#v("plan.one_sided") and its Holm steps), and each claim's interval is widened to the
level matching its step. The verdict is read off these corrected intervals at every rate
of the claim: _reproduced_ when they lie at or above the threshold (equivalently, the
corrected $p$ is below #v("plan.one_sided")), _exceeded_ when, besides, they clear the
paper's level plus the tolerance (the method does better than the paper says),
_inconclusive_ when an interval contains the threshold (the data cannot tell),
_contradicted_ when one lies wholly below it, and _n/a_ when no unit has the statistic.
Beside the verdict the study reports the rates of its whole grid where the corrected lower
bound clears the threshold, the mean gap between targets in samples at the worst rate (below
4 samples the targets' curvature is quantised), and for the drop its shape: the first rate
whose pooled $r$ falls below its plateau (the median $r$ of the rates before) by more than
the drop's threshold. A correlation of fewer
than #v("plan.min_pairs") pairs, or against a reference whose spread at the targets is below
#v("plan.min_reference_sd"), is n/a. The reference is the #v("plan.reference") instantaneous
measures, the only one the paper had; the synthetic families are also judged against their
exact derivatives. Each unit gets a verdict of its own, uncorrected, from its own interval
at every rate of the claim (a recording: its bootstrap interval; a family: the $t$ interval
over its seeds): these tallies describe, they do not decide.

Exact DPPLA is compared with each baseline (#v("plan.baselines")) on each claim's
statistic, the partial curvature correlation and the applications (at rate
#v("plan.applications_rate")): the paired difference per unit (a correlation on the same
bootstrap windows of each gesture, at each of the rates #v("comparisons.rates") and averaged
over the claim's rates; an application by gesture, with no windows), pooled over the units
with a $t$ interval and corrected within its family: one family per rate and one over the
claims' rates, on the domain and, apart, on the controls. The sensitivity of the
primary verdicts is measured over every value of the #v("plan.sensitivity_sweeps")
sweeps, and the acceleration breakpoint is tested as a time-scale law on reaches of
#v("plan.timescale_strokes") s strokes sampled at #v("plan.timescale_rates") Hz.

#figure(
  csv-table(v("files.plan"), columns: (0.9fr, 1.5fr, 1.6fr), size: 6.8pt),
  caption: [The analysis plan: each claim in the paper's words and the test it is read as
    (the threshold is the paper's level less the stated tolerance; a claim over a range of
    rates must hold at every rate of it).],
) <tab-plan>
