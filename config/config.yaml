# The default study (validated against workflow/schemas/config.schema.yaml).
data_dir: resources/mocap
fs: 120.0
seed: 2026
max_gap_s: 0.1
filter:
  cutoff_hz: 10.0
  order: 4
# the paper's grid (0.50-0.95) and three rates beyond it, where the acceleration's fall is
# seen whole (its shape: where r leaves its plateau); each claim is judged on its own rates
rates: [0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 0.97, 0.98, 0.99]
# The differentiation of the instantaneous reference, chosen by the stated criterion of
# dppla_bench.study.science.kinematics.choose_differentiation: among the candidates whose derivative
# keeps the band of the position filter (-3 dB at or above the filter's, 8.96 Hz for 10 Hz
# order 4 zero-phase) and whose cost is linear in the samples, the least mean error rank
# against the synthetic ground truth. Savitzky-Golay over 0.1 s keeps 9.6 Hz; over 0.2 s,
# 5.1 Hz (a second low-pass the targets do not see), so 0.2 s is excluded although its
# curvature error is lower; the smoothing spline ranks better but takes 36 s for one
# 10000-sample gesture (the summary says so).
differentiation:
  method: savgol
  params:
    window_s: 0.1
    polyorder: 3
differentiation_candidates:
  - {method: finite_difference, params: {order: 2}}
  - {method: finite_difference, params: {order: 4}}
  - {method: savgol, params: {window_s: 0.05, polyorder: 3}}
  - {method: savgol, params: {window_s: 0.1, polyorder: 3}}
  - {method: savgol, params: {window_s: 0.2, polyorder: 3}}
  - {method: savgol, params: {window_s: 0.3, polyorder: 3}}
  - {method: spline, params: {}}
target_curvature: mean
# a moving-block bootstrap over time: windows of block_s seconds (about one stroke), the
# same stretch of motion at every rate and the same windows for every method of a gesture
bootstrap:
  n_resamples: 1000
  block_s: 1.0
  level: 0.95
# Synthetic families, 5 seeds each (ids name_s<seed>-<noise>mm, family name-<noise>mm): natural
# reaches and their constant-speed control (the same paths at constant speed within each
# stroke, so speed carries no geometry; seed k is the same path in both), drawings that
# vary shape (ellipse, limacon, figure-eight, free curves), size and tempo between strokes
# under the 2/3 power law and their constant-speed control, 6-D poses and 9-D joints.
# 3000 samples (25 s) per gesture. The reach control's speed ramps at its junctions are short
# (ramp_s, s): the paths bend most at their ends, where the ramps slow it down.
synthetic:
  - {name: reach, kind: reach, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {}}
  - {name: reach_cs, kind: reach, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {timing: constant_speed, ramp_s: 0.05}}
  - {name: draw_varied, kind: draw_varied, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {}}
  - {name: draw_varied_cs, kind: draw_varied, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {timing: constant_speed}}
  - {name: pose6d, kind: pose6d, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {}}
  - {name: joints, kind: joints, n_samples: 3000, seeds: [1, 2, 3, 4, 5], noise_mm: [0.5], params: {}}
  # the paper's regime: arm end-points of about 10000 frames at 120 Hz (83 s), three seeds each
  - {name: reach_10k, kind: reach, n_samples: 10000, seeds: [1, 2, 3], noise_mm: [0.5], params: {}}
  - {name: draw_varied_10k, kind: draw_varied, n_samples: 10000, seeds: [1, 2, 3], noise_mm: [0.5], params: {}}
# The recordings: one row per file of data_dir in a TSV sheet (columns and syntax:
# workflow/schemas/recordings.schema.yaml; draft one with `dppla-bench sheet DIR`).
recordings_sheet: config/recordings.tsv
methods:
  dppla: {}
  dppla_window: {w: 16.0}
  dppla_reduced: {width: 2, max_iter: 20, tol: 1.0e-5, w: 4.0}
  dppla_nested: {ratio: 4.0, w: 4.0, width: 2, max_iter: 10, tol: 1.0e-6}
  curvature_extrema: {min_separation_s: 0.05}
  douglas_peucker: {}
  uniform: {}
# The analysis plan, stated before the data (printed at the top of results/summary.md).
# Each claim of the paper has a reading (at_least: r at or above the threshold, the
# paper's level less the tolerance; band: within level +- tolerance), a primary endpoint
# (the statistic of `measure` against the `reference`, at every rate of `rates`, pooled
# over the domain's units) and a domain (by default 3-D arm or hand end-points: the
# synthetic families and the recordings listed, each generator counted once; a family
# under `lengths` is the same generator at another length, a length check reported
# beside its sibling; the controls and the other dimensions get their own table and
# never enter the paper's tallies). Verdicts, read off the corrected interval at the
# claim's worst rate: reproduced (the interval at or above the threshold), exceeded
# (besides, at or above level + tolerance: the paper undersells it), inconclusive (the
# interval contains the threshold), contradicted (wholly below it), n/a (too few
# targets: fewer than min_pairs pairs, or a degenerate truth: the reference's spread
# below min_reference_sd). Beside each verdict: the rates of the whole grid where the
# claim holds (corrected lower bound at or above the threshold); for a drop, where the
# pooled r first falls below its plateau (the median r of the rates before) by more
# than the drop's threshold; the mean gap between targets in samples at the worst rate
# (below 4 samples the target curvature is quantised). Intervals: units pooled on
# Fisher's z with a t interval over units (a family is one unit: the mean of its seeds);
# per gesture, the bootstrap over blocks of time. The primary endpoints are corrected
# together (one-sided Holm at alpha / 2, the two-sided intervals at the matching
# levels); the comparisons with the baselines (paired on the same bootstrap windows)
# are corrected among themselves. Secondary tables (tables/secondary.csv): the primary
# endpoints on the recordings only, the synthetic families only, each unit left out,
# and each length check in place of its sibling.
plan:
  alpha: 0.05
  correction: holm
  reference: estimated
  min_pairs: 20
  min_reference_sd: 1.0e-9
  baselines: [uniform, douglas_peucker, curvature_extrema]
  # the rates at which each correlation is compared with the baselines (a row per statistic,
  # baseline and rate; Holm within each rate, and within the claims' rates averaged, per domain
  # and, apart, on the controls): the differences live near the high rates
  comparison_rates: [0.80, 0.90, 0.95]
  domain:
    families: [reach, draw_varied]
    lengths: {reach_10k: reach, draw_varied_10k: draw_varied}
  # the recordings of the domain are the sheet's role column (domain, control, stress, other,
  # excluded; config/recordings.tsv), never named here; these rules, stated before the data and
  # read off the sheet's rate and frames, flag a recording (the summary and tables/regime.csv say
  # so) without taking it out: only the role excluded does
  flags: {min_duration_s: 10.0, min_source_hz: 60.0}
  controls: [reach_cs, draw_varied_cs]
  claims:
    velocity: {measure: velocity, statistic: pearson, paper: "r close to 1 at every rate 0.50-0.95", quote: close to 1, reading: at_least, level: 1.0, tolerance: 0.05, rates: [0.50, 0.95]}
    acceleration: {measure: acceleration, statistic: pearson, paper: "r about 0.9 up to 0.70", quote: about 0.9, reading: at_least, level: 0.90, tolerance: 0.05, rates: [0.50, 0.70]}
    acceleration_drop: {measure: acceleration, statistic: drop, paper: "r falls abruptly beyond 0.70", quote: falls abruptly, reading: at_least, level: 0.10, tolerance: 0.0, rates: [0.70, 0.80]}
    curvature: {measure: curvature, statistic: pearson, paper: "r about 0.85 up to 0.80", quote: about 0.85, reading: at_least, level: 0.85, tolerance: 0.05, rates: [0.50, 0.80]}
    segmentation: {measure: segmentation, statistic: kappa_w, paper: "great similarity of the codings of v kappa and V_Tg K_Tg", quote: great similarity, reading: at_least, level: 0.60, tolerance: 0.0, rates: [0.80, 0.80]}
  # the applications, against the baselines at one stated rate (no paper level)
  applications:
    rate: 0.80
    segmentation: [kappa_w, f1_target]
    synthesis: [joint_rmse_deg_aligned, endpoint_rmse_targets, joint_rmse_deg]
    # no test of the method: for evenly spaced keys V_Tg K_Tg ranks against v kappa (their
    # kappa is negative by construction), so DPPLA's kappa advantage over uniform keys says
    # nothing of turning. An amendment after the first runs showed it (issue 28), and one
    # that takes a win away from the method; the turning rate over time compares them fairly
    not_compared: {kappa_w: [uniform]}
# the regime table (tables/regime.csv): per recording, pooled with and without the recordings
# of at least long_s seconds, and each long recording on consecutive windows of windows_s
regime:
  long_s: 30.0
  windows_s: [10.0, 20.0, 40.0]
# the sensitivity of the primary verdicts: every value of these sweeps of config/sweeps/,
# each recomputed on the domain's gestures (no bootstrap: the primary endpoints pool units;
# the first `seeds` seeds of each family: the per-seed work coarsened, not the intervals)
sensitivity:
  sweeps: [cutoff, noise, differentiation, block, min_pairs, target_curvature]
  n_resamples: 0
  seeds: 2
# the acceleration breakpoint as a time-scale law: reaches of fixed stroke duration at
# several sampling rates; the breakpoint in strokes "collapses" when its coefficient of
# variation across conditions is at most max_cv
timescale:
  strokes_s: [0.4, 0.8, 1.2, 2.0]
  rates_hz: [60, 120, 240]
  seeds: [1, 2]
  duration_s: 40.0
  noise_mm: 0.5
  max_cv: 0.25
  # the law's own grid of rates (the study's stop at 0.95, where 14 of the 24 reaches had not
  # yet fallen); the breakpoint is the first rate whose r is more than delta below its
  # plateau (the median r of the first plateau_rates rates); a reach that never falls is
  # censored and enters the collapse only as a bound
  rates: [0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 0.97, 0.98, 0.99]
  delta: 0.10
  plateau_rates: 3
  # sustained: the fall is the first rate from which r stays below the level (the 2 s strokes
  # dip and recover near a 0.06 s gap before they fall); first: the first rate below it
  fall: sustained
segmentation:
  n_levels: 7
  min_duration_s: 0.2
  tolerance_s: 0.1
  velocity_threshold: 0.1
  angle_deg: 45.0
  # The primary reading, stated before the run: the codings of v kappa and V_Tg K_Tg are compared
  # at the targets in motion only (estimated speed above gate_speed times the gesture's
  # 95th-percentile speed, the velocity baseline's own threshold), since v kappa at rest is
  # noise. kappa_w, share_same, spearman, n_used, kappa_low/high read this gate; the tables also
  # carry both gates (*_all, *_gated) and the turning and density proxies.
  gate: moving
  gate_speed: 0.1
synthesis:
  methods: [dppla, curvature_extrema, douglas_peucker, uniform]
  rates: [0.50, 0.80, 0.90, 0.95]
  interpolation: linear
  space: joint
  scale: fit
  align: true
  margin: 0.95
  damping: 0.02
  max_iter: 30
  tol: 1.0e-5
  unreachable_tol: 0.01
  length_scale: 0.1
  # a configuration switch: a joint jump above switch_deg (deg) between solved samples while the
  # end-effector moves less than switch_share of what the jump moves it at full reach
  switch_deg: 30.0
  switch_share: 0.1
rate_distortion:
  # the synthetic families compressed; the recordings: the sheet's compress column
  gestures: [reach-0.5mm, draw_varied-0.5mm]
  shares: [0.02, 0.05, 0.1, 0.2, 0.3]
  # the keyed schemes of the paper's kind, the DPPLA knot-density splines, and their peers
  # (benchmarks/compression.py runs every scheme of dppla_bench.compression.rate_distortion.SCHEMES)
  schemes: [dppla_linear, dppla_bezier, dppla_hermite, douglas_peucker, curvature_extrema, uniform_spline,
            dppla_density3, dppla_density5, dppla_density3_pc, dppla_density5_pc, uniform_lsq3, fitpack, fitpack_lsq]
  blender_ratios: [0.9, 0.95, 0.98, 0.99]
  blender_errors_m: [3.0e-4, 1.0e-3]
  max_share: 0.31
  # whole postures (every joint, d = 129), against Blender keyed per channel: the recordings
  # whose sheet row says skeleton yes
  skeleton_schemes: [dppla_linear, uniform_spline, uniform_lsq3, dppla_density3, dppla_density5, dppla_density3_pp]
  skeleton_blender_ratios: [0.95, 0.99]
figures:
  rate: 0.80
benchmark:
  sizes: [250, 500, 1000, 2000, 5000, 10000]
  large_sizes: [100000]
  rates: [0.5, 0.8, 0.9, 0.95]
  dims: [3, 6]
  repeats: 3
  ruptures_sizes: [240]
  ruptures_rate: 0.8333  # M = 40 at n = 240
  # the exact method alone at a whole skeleton's dimension (43 joints), one run each
  wide_sizes: [10000, 100000]
  wide_dims: [129]
  wide_rates: [0.9]
