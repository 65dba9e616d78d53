#import "../template.typ": *

= Introduction

A captured gesture is a long, dense sequence of postures, and most of its samples can be
predicted from their neighbours. The paper reproduced here @dppla-paper keeps only a few of
them: DPPLA (dynamic programming piecewise linear approximation, first used for gesture by
its authors @marteau-adaptive) chooses, among all sets of $M$ samples of a trajectory that
keep both ends, the one whose linear interpolation in time has the least sum of squared
errors. The kept samples, the _targets_, are then read as a motion signal of their own:
from the targets alone the paper derives a velocity $V_"Tg"$ (the distance between the two
neighbouring targets over the time between them), an acceleration $A_"Tg"$ and an inverse
target distance $K_"Tg"$, a proxy of curvature, so that targets gather where the movement
is slow and curved, as the two-thirds power law of drawing movements
@lacquaniti-power-law would predict. It then uses the targets to compress gestures, to
segment them with a #v("plan.n_levels")-level coding of the product $V_"Tg" K_"Tg"$, and to
synthesise them with an inverse-kinematics arm driven by the targets only
@gibet-curvature. From one arm end-point recording it claims:

#for id in v("claim_ids") [
  - #emph(v("claims." + id + ".title")): #v("claims." + id + ".paper").
]

This paper re-measures each claim with an open, scripted study. The claims are read as
tests fixed before the data (@sec-plan), judged on their value pooled over the units of
the study's domain, and reported whatever their outcome: @tab-claims gives them at a
glance, @sec-results one by one with their units and the baselines, @sec-compression and
@sec-applications the applications, @sec-limitations what goes against the method and
@sec-repro how to rebuild this document from the study.

#figure(
  csv-table(v("files.claims"), columns: (1.0fr, 1.5fr, 1.5fr, 0.85fr, 1.3fr, 0.6fr, 0.75fr), claim-col: 3),
  caption: [The claims at a glance. _The paper_: the claim in the paper's words; _read
    as_: the test fixed before the data (@sec-plan); _verdict_, read off the corrected interval: reproduced, exceeded (better
    than the paper says), inconclusive (the interval contains the threshold), contradicted
    (wholly below it), or n/a; _pooled_: the claim's statistic pooled
    over the #v("study.n_domain") units of the domain at the claim's worst rate, with its
    95% t interval over units; _corrected p_: the one-sided p value of the test,
    #v("plan.correction")-corrected across the #v("plan.n_claims") claims; _holds at_: the
    rates of the whole grid where the corrected lower bound clears the threshold.],
  placement: top,
  scope: "parent",
) <tab-claims>
