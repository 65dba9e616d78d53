#import "../template.typ": *

// the verdict words stand out (they come from values.json with the sentences)
#show regex("\b(reproduced|exceeded|inconclusive|contradicted)\b"): it => verdict(it.text)

We reproduce DPPLA @dppla-paper, a dynamic programme that keeps the samples ("targets") of
a multidimensional trajectory whose time-linear interpolation has the least squared error,
and the paper's claim that velocity, acceleration and curvature computed from the targets
alone follow the instantaneous ones over a wide range of compression rates. Each claim is
read as a test fixed before the data and judged on its value pooled over
#v("study.domain_phrase") at its worst compression rate, with #v("plan.correction")
correction across the claims. #v("abstract.tally")
#for s in v("abstract.sentences") [#s ]
Against uniform sampling, Douglas-Peucker and curvature extrema, on the domain at the
rates #v("comparisons.rates") and the applications' rate, exact DPPLA is better in
#v("comparisons.better") of #v("comparisons.n") paired comparisons and a baseline in
#v("comparisons.worse").
#if available("sensitivity") [
  Over #v("sensitivity.values") values of the #v("sensitivity.sweeps") sweeps,
  #v("sensitivity.flipped") of #v("sensitivity.n") primary verdicts change.
]
#if available("compression") and has("compression.share") [
  As a compressor, at #v("compression.share") of the raw floats DPPLA's median error is
  #v("compression.linear") mm with linear and #v("compression.bezier") mm with Bezier
  segments#if has("compression.best_peer") [, against #v("compression.best_peer_rmse") mm for the best
  peer (#v("compression.best_peer"))].
]
