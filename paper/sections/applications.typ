#import "../template.typ": *

= Applications <sec-applications>

== Segmentation

#if not available("segmentation") [
  The study wrote no segmentation table for the domain.
] else [
  The paper codes $v kappa$ and $V_"Tg" K_"Tg"$ on #v("plan.n_levels") equal-frequency
  levels and reads the phases of a gesture from the coded product (@fig-segmentation).
  What the target product measures: at a target with gaps $Delta t$ before and after,
  $V_"Tg" K_"Tg" = (2 slash Delta t) dot "chord" slash "arc"$, the density of targets in time
  times the straightness of the path between its neighbours. It follows $v kappa$ only as far
  as the targets sit where the path turns; for evenly spaced keys it ranks against it, so a
  kappa advantage of DPPLA over uniform keys is no evidence of turning. The codings are
  compared at the moving samples only ($v kappa$ is noise at rest).
  Over the #v("segmentation.n_gestures") gestures of the domain at rate
  #v("segmentation.rate"), the weighted kappa of the two codings ranges over
  #v("segmentation.kappa") and the share of targets on the same level over
  #v("segmentation.share_same"). Boundaries are placed at the peaks of the coded product
  and matched within #v("plan.tolerance_s") s to the known stroke boundaries of the
  #v("segmentation.n_known") synthetic gestures: the boundary F1 of the targets ranges over
  #v("segmentation.f1_target"), against #v("segmentation.f1_instantaneous") for the
  instantaneous product and #v("segmentation.f1_velocity") for a velocity-threshold
  baseline. #v("segmentation.comparisons_f1")

  #study-figure("segmentation", [The #v("plan.n_levels")-level coding on
    #raw(v("figures.segmentation.gesture")) at compression rate #v("plan.figure_rate"):
    the level of $v kappa$ at every sample and of $V_"Tg" K_"Tg"$ at the targets, from the
    lowest (black) to the highest (red), with the known stroke boundaries. Levels are
    septiles of the whole gesture; one deterministic coding, so no uncertainty is
    drawn.]) <fig-segmentation>
]

== Synthesis

#if not available("synthesis") [
  The study wrote no synthesis table.
] else [
  An arm (shoulder and elbow, with human segment lengths and joint limits) follows each
  gesture by damped least-squares inverse kinematics (damping #v("plan.damping"), in
  #v("plan.synthesis_space") space), driven once by the full filtered trajectory and once
  by the targets only, interpolated (#v("plan.synthesis_interpolation")), at rates
  #v("plan.synthesis_rates"), for #v("synthesis.n_gestures") gestures and the methods
  #v("synthesis.methods"). Driven by the full trajectory the arm's median end-point error
  is #v("synthesis.rmse_full") mm; driven by DPPLA's targets it is #v("synthesis.rmse_low")
  mm at rate #v("synthesis.rate_low") and #v("synthesis.rmse_high") mm at rate
  #v("synthesis.rate_high"), with #v("synthesis.saved_low") and #v("synthesis.saved_high")
  of the IK iterations saved. At the highest rate the least median error is that of
  #v("synthesis.best_high") (#v("synthesis.best_high_rmse") mm).
  The IK can switch its arm's configuration between two postures that put the hand at the
  same place; the joint error is therefore also given with the switches left out (the
  target-driven joints against an IK of the full trajectory started from them at each
  target): #v("synthesis.comparisons_aligned") Over every sample:
  #v("synthesis.comparisons_joint") @tab-synthesis gives every method and rate
  #if has("figures.synthesis_error") [and @fig-synthesis-error
  #if has("figures.wrist") [and @fig-wrist] two examples].

  #figure(
    csv-table(v("files.synthesis"), columns: (1.45fr, 0.5fr, 1.45fr, 0.9fr, 0.9fr, 0.85fr), size: 6.8pt),
    caption: [Synthesis by inverse kinematics driven by the targets: per method and rate,
      the median over the #v("synthesis.n_gestures") gestures of the end-point RMSE against
      the original (the largest in brackets), of the joint-angle RMSE against the arm
      driven by the full trajectory, and of the share of IK iterations saved. Each run is
      deterministic: medians and maxima, no interval.],
  ) <tab-synthesis>

  #if has("figures.synthesis_error") [
    #study-figure("synthesis_error", [Targets along the frame axis (top) and the end-point
      error of the target-driven arm against the original (bottom, mm) for
      #raw(v("figures.synthesis_error.gesture")) at compression rate
      #v("plan.figure_rate"). One deterministic run: no uncertainty.]) <fig-synthesis-error>
  ]
  #if has("figures.wrist") [
    #study-figure("wrist", [Wrist trajectory of #raw(v("figures.wrist.gesture")) in 3-D (m):
      the original (filtered), the targets linearly interpolated, and the output of the arm
      driven by them, at compression rate #v("plan.figure_rate"). One deterministic run: no
      uncertainty.]) <fig-wrist>
  ]
]
