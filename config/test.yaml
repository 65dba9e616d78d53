# A tiny study for the tests: a short two-seed family, one recording, three rates.
data_dir: resources/mocap
fs: 120.0
seed: 7
max_gap_s: 0.1
filter:
  cutoff_hz: 10.0
  order: 4
rates: [0.50, 0.80, 0.95]
differentiation:
  method: savgol
  params:
    window_s: 0.1
    polyorder: 3
differentiation_candidates:
  - {method: finite_difference, params: {order: 2}}
  - {method: savgol, params: {window_s: 0.1, polyorder: 3}}
target_curvature: mean
bootstrap:
  n_resamples: 200
  block_s: 1.0
  level: 0.95
synthetic:
  - {name: reach, kind: reach, n_samples: 600, seeds: [1, 2], noise_mm: [0.5], params: {}}
recordings_sheet: config/test_recordings.tsv
methods:
  dppla: {}
  dppla_window: {w: 16.0}
  dppla_reduced: {width: 2, max_iter: 20, tol: 1.0e-5, w: 4.0}
  dppla_nested: {ratio: 4.0, w: 4.0, width: 2, max_iter: 10, tol: 1.0e-6}
  curvature_extrema: {min_separation_s: 0.05}
  douglas_peucker: {}
  uniform: {}
sensitivity:
  sweeps: [cutoff]
  n_resamples: 100
  seeds: 1
timescale:
  strokes_s: [0.5, 1.0]
  rates_hz: [60, 120]
  seeds: [1]
  duration_s: 10.0
  noise_mm: 0.5
  max_cv: 0.25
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
  rates: [0.50, 0.80, 0.95]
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
  switch_deg: 30.0
  switch_share: 0.1
rate_distortion:
  shares: [0.05, 0.2]
  blender_ratios: [0.95]
  blender_errors_m: [1.0e-3]
  skeleton_schemes: [uniform_lsq3, dppla_density3]
  skeleton_blender_ratios: [0.95]
figures:
  rate: 0.80
benchmark:
  sizes: [300, 600]
  large_sizes: [3000]
  rates: [0.5, 0.9]
  dims: [3]
  repeats: 1
  ruptures_sizes: [240]
  ruptures_rate: 0.8333  # M = 40 at n = 240
  wide_sizes: [1000]
