$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the dppla-bench study (every key is described and has a default).
type: object
additionalProperties: false
properties:
  data_dir:
    type: string
    description: Directory holding the real recordings (relative to the working directory).
    default: resources/mocap
  sweep:
    type: [string, "null"]
    description: "Name of a sweep in config/sweeps/ (or a path to a sweep file): run the study once per value under results/sweeps/<name>/; null runs the study in results/."
    default: null
  synthetic_noise_mm:
    type: [number, "null"]
    minimum: 0
    description: "When set, every synthetic gesture is made at this one noise level (mm) instead of its own noise_mm list (the noise sweep); null keeps each entry's list."
    default: null
  fs:
    type: number
    exclusiveMinimum: 0
    description: Study sampling rate in Hz; recordings are resampled to it.
    default: 120.0
  seed:
    type: integer
    minimum: 0
    description: Base seed of all randomness (bootstrap resamples).
    default: 2026
  max_gap_s:
    type: number
    minimum: 0
    description: Longest gap (s) filled by cubic interpolation; longer gaps are errors.
    default: 0.1
  filter:
    type: object
    description: Zero-phase Butterworth low-pass applied before anything else.
    default: {cutoff_hz: 10.0, order: 4}
    additionalProperties: false
    properties:
      cutoff_hz:
        type: number
        exclusiveMinimum: 0
        description: Cut-off frequency in Hz.
        default: 10.0
      order:
        type: integer
        minimum: 1
        maximum: 12
        description: Filter order.
        default: 4
  rates:
    type: array
    description: Compression rates swept (each in [0, 1)).
    default: [0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95]
    minItems: 1
    uniqueItems: true
    items:
      type: number
      minimum: 0
      exclusiveMaximum: 1
  differentiation:
    type: object
    description: Differentiation of the instantaneous kinematics (pysindy).
    default: {method: savgol, params: {window_s: 0.2, polyorder: 3}}
    additionalProperties: false
    properties:
      method:
        type: string
        enum: [finite_difference, savgol, spline, kalman]
        description: Differentiation method.
        default: savgol
      params:
        type: object
        description: Options of the method (see dppla_bench.signals.kinematics.DIFFERENTIATORS).
        default: {}
  differentiation_candidates:
    type: array
    description: Differentiation methods compared against the synthetic ground truth.
    default: []
    items:
      type: object
      additionalProperties: false
      properties:
        method:
          type: string
          enum: [finite_difference, savgol, spline, kalman]
          description: Differentiation method.
          default: savgol
        params:
          type: object
          description: Options of the method.
          default: {}
      required: [method]
  target_curvature:
    type: string
    enum: [mean, next]
    description: "Inverse target distance: 2/(D_{i-1}+D_i) (mean) or 1/D_i (next)."
    default: mean
  bootstrap:
    type: object
    description: "Moving-block bootstrap of the correlations, over time: the same windows for every method and rate of a gesture."
    default: {n_resamples: 1000, block_s: 1.0, level: 0.95}
    additionalProperties: false
    properties:
      n_resamples:
        type: integer
        minimum: 0
        description: Number of resamples (0 for no interval).
        default: 1000
      block_s:
        type: number
        exclusiveMinimum: 0
        description: "Window length in seconds (the same stretch of motion at every rate); about one stroke."
        default: 1.0
      level:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        description: Coverage of the interval.
        default: 0.95
  synthetic:
    type: array
    description: Synthetic gestures; one gesture per noise level.
    default: []
    items:
      type: object
      additionalProperties: false
      required: [name, kind]
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9_]+$"
          description: Name of the gesture (ids are name-<noise>mm).
          default: reach
        kind:
          type: string
          enum: [reach, draw, draw_varied, pose6d, joints]
          description: The gesture's generator (make_gesture's generator; the key keeps its name kind).
          default: reach
        n_samples:
          type: integer
          minimum: 64
          description: Number of samples.
          default: 10000
        seed:
          type: integer
          minimum: 0
          description: Seed of the generator and its noise.
          default: 0
        seeds:
          type: [array, "null"]
          description: "Seeds of a family: one gesture per seed (ids name_s<seed>-<noise>mm); replaces seed; null: the one seed."
          default: null
          minItems: 1
          uniqueItems: true
          items: {type: integer, minimum: 0}
        noise_mm:
          type: array
          description: Noise levels (standard deviation, mm).
          default: [0.5]
          minItems: 1
          items: {type: number, minimum: 0}
        params:
          type: object
          description: Options of the generator (see dppla_bench.data.gestures.synthetic).
          default: {}
  recordings_sheet:
    type: [string, "null"]
    description: "The recordings sheet: a TSV file (relative to the working directory) with one row per recording of data_dir, validated by workflow/schemas/recordings.schema.yaml (columns, list syntax a;b); draft one with `dppla-bench sheet DIR`. null: no sheet."
    default: null
  recordings:
    type: array
    description: "Recordings listed in the config itself (the fields of the sheet's study columns; frames is the sheet's stretch), read after the sheet's rows; for one-off additions."
    default: []
    items:
      type: object
      additionalProperties: false
      required: [name, file, endpoint, origin]
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9_]+$"
          description: Name of the gesture.
          default: recording
        file:
          type: string
          description: File name inside data_dir (C3D, TRC or BVH).
          default: ""
        endpoint:
          description: End-point marker or joint, or a list whose midpoint is meant.
          default: ""
          oneOf:
            - {type: string}
            - {type: array, items: {type: string}, minItems: 1}
        origin:
          description: Shoulder marker or joint (or a list, midpoint).
          default: ""
          oneOf:
            - {type: string}
            - {type: array, items: {type: string}, minItems: 1}
        units:
          type: [string, "null"]
          enum: [m, mm, cm, dm, in, null]
          description: Length unit, when the file declares none (BVH); null keeps the file's own.
          default: null
        axes:
          description: "Body frame, a BVH joint or three markers."
          default: null
          oneOf:
            - {type: string}
            - {type: array, items: {type: string}, minItems: 3, maxItems: 3}
            - {type: "null"}
        frames:
          type: [array, "null"]
          description: Usable stretch [start, stop) in frames.
          default: null
          items: {type: integer, minimum: 0}
          minItems: 2
          maxItems: 2
        max_gap_s:
          type: [number, "null"]
          minimum: 0
          description: Longest gap filled for this recording; null uses the global max_gap_s.
          default: null
  methods:
    type: object
    description: "Options of the target-selection methods: one block per registered method, generated from its spec (dppla_bench.methods.SPECS) by dppla_bench.study.pipeline.config.load_schema; every registered method runs, with its defaults where the config sets none."
    default: {dppla: {}}
    minProperties: 1
  segmentation:
    type: object
    description: Segmentation by the coded product of velocity and curvature.
    default: {}
    additionalProperties: false
    properties:
      n_levels: {type: integer, minimum: 2, description: Equal-frequency levels (the paper's 7)., default: 7}
      min_duration_s: {type: number, minimum: 0, description: Boundaries closer than this are merged (s)., default: 0.2}
      tolerance_s: {type: number, exclusiveMinimum: 0, description: Tolerance of a boundary match (s)., default: 0.1}
      velocity_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: Movement threshold of the velocity baseline (fraction of the 95th percentile speed)., default: 0.1}
      angle_deg: {type: number, minimum: 0, maximum: 180, description: Direction change of the velocity baseline (degrees)., default: 45.0}
      gate: {type: string, enum: [moving, all], description: "The primary reading of the codings' agreement (kappa_w, share_same, spearman, n_used, kappa_low, kappa_high): at the targets in motion only (moving: estimated speed above gate_speed times the 95th-percentile speed; v kappa at rest is noise) or at every target (all). Both are also reported (*_gated, *_all).", default: moving}
      gate_speed: {type: number, minimum: 0, exclusiveMaximum: 1, description: "The speed gate of the moving reading, a fraction of the gesture's 95th-percentile estimated speed (0: every sample of positive speed).", default: 0.1}
  synthesis:
    type: object
    description: Inverse-kinematics synthesis from the trajectory and from the targets.
    default: {}
    additionalProperties: false
    properties:
      methods:
        type: array
        description: Methods whose targets drive the arm (each must be in methods).
        default: [dppla]
        minItems: 1
        items: {type: string}  # enum: the registered methods (load_schema)
      rates:
        type: array
        description: Compression rates synthesised (each must be in rates).
        default: [0.80]
        minItems: 1
        items: {type: number, minimum: 0, exclusiveMaximum: 1}
      interpolation: {type: string, enum: [linear, minjerk], description: Interpolation between targets., default: linear}
      space: {type: string, enum: [joint, cartesian], description: "IK at the targets with joint angles interpolated (joint), or IK on the interpolated path (cartesian).", default: joint}
      scale: {type: string, enum: [fit, none, reject], description: "Gestures beyond the arm's reach are scaled (fit), counted as unreachable (none) or rejected.", default: fit}
      align: {type: boolean, description: "Rotate a recording (laboratory axes) so that its mean direction from the shoulder is the arm's start direction.", default: true}
      margin: {type: number, exclusiveMinimum: 0, maximum: 1, description: Fraction of the reach a fitted gesture may use., default: 0.95}
      damping: {type: number, exclusiveMinimum: 0, description: DLS damping (m)., default: 0.02}
      max_iter: {type: integer, minimum: 1, description: IK iterations per frame., default: 30}
      tol: {type: number, exclusiveMinimum: 0, description: IK tolerance (m)., default: 1.0e-5}
      unreachable_tol: {type: number, exclusiveMinimum: 0, description: Final error above which a frame counts as unreachable (m)., default: 0.01}
      length_scale: {type: number, exclusiveMinimum: 0, description: m/rad of the orientation of a 6-D pose., default: 0.1}
      switch_deg: {type: number, exclusiveMinimum: 0, description: "A configuration switch: a step between solved samples whose largest joint change exceeds this (deg)...", default: 30.0}
      switch_share: {type: number, exclusiveMinimum: 0, maximum: 1, description: "... while the end-effector moves less than this share of what the joint change moves it at the arm's full reach.", default: 0.1}
  rate_distortion:
    type: object
    description: Reconstruction error against stored floats per gesture (the compression benchmark).
    default: {}
    additionalProperties: false
    properties:
      gestures:
        type: [array, "null"]
        description: "Synthetic families compressed (name-<noise>mm), their first seed; null: every one. The recordings compressed are the sheet's compress column."
        default: null
        items: {type: string}
      shares:
        type: array
        description: Float budgets as shares of the raw n*d numbers (Blender's own shares are added).
        default: [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5]
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
      schemes:
        type: array
        description: "Schemes compared (keys of dppla_bench.compression.rate_distortion.SCHEMES; benchmarks/compression.py runs them all)."
        default: [dppla_linear, dppla_bezier, dppla_hermite, douglas_peucker, curvature_extrema, uniform_spline]
        minItems: 1
        items: {type: string}  # the enum: the scheme registry's names (study.pipeline.config.load_schema)
      max_share:
        type: number
        description: The spline schemes (run at a float budget) run at the budgets up to this share of the raw floats.
        default: 0.31
        exclusiveMinimum: 0
        maximum: 1
      skeletons:
        type: [array, "null"]
        description: "Recordings compressed as whole postures (every marker or joint relative to the recording's origin, rows labelled <name>:all); null: the sheet's skeleton column (the default; set only to override it)."
        default: null
        items: {type: string}
      skeleton_schemes:
        type: array
        description: Schemes of the whole postures (keys of SCHEMES).
        default: [uniform_spline, dppla_density3]
        minItems: 1
        items: {type: string}  # the enum: the scheme registry's names (study.pipeline.config.load_schema)
      skeleton_blender_ratios:
        type: array
        description: Blender Decimate ratio mode for the whole postures (one F-curve per channel, so the slowest peer).
        default: [0.95, 0.99]
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      blender:
        type: boolean
        description: Run Blender's F-curve Decimate (the optional peers extra); without bpy the table says it was not run.
        default: true
      blender_ratios:
        type: array
        description: Blender Decimate ratio mode, shares of keys removed.
        default: [0.8, 0.9, 0.95, 0.98, 0.99, 0.995]
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      blender_errors_m:
        type: array
        description: Blender Decimate error mode, error margins in metres.
        default: [1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3]
        items: {type: number, exclusiveMinimum: 0}
  regime:
    type: object
    description: "The regime table (tables/regime.csv): per recording its length, rate, role, stroke duration and each claim's statistic and verdict; the pooled verdicts with and without the long recordings; each long recording's statistics on windows."
    default: {}
    additionalProperties: false
    properties:
      long_s: {type: number, exclusiveMinimum: 0, default: 30.0, description: "A recording at least this long (s, at fs) is long: the pooled verdicts are also given without the long recordings, and its statistics on windows."}
      windows_s: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [10.0, 20.0, 40.0], description: "Window lengths (s): each long recording's statistics on its consecutive windows of each length (the targets of the whole recording inside the window)."}
  plan:
    type: object
    description: "The analysis plan, stated before the data (see config/config.yaml): each claim's reading, primary endpoint and domain; the correction; the baselines."
    additionalProperties: false
    required: [alpha, correction, reference, min_pairs, min_reference_sd, baselines, domain, controls, claims, applications]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "Two-sided family-wise level (each one-sided test at alpha / 2)."}
      correction: {type: string, enum: [holm, bh, none], description: "Across the primary endpoints, and separately across the comparisons: Holm (family-wise), Benjamini-Hochberg (false discovery rate) or none."}
      reference: {type: string, enum: [estimated, exact], description: The primary reference of the correlations.}
      min_pairs: {type: integer, minimum: 3, description: A correlation of fewer pairs is n/a.}
      min_reference_sd: {type: number, minimum: 0, description: "A reference whose spread at the targets is below this is degenerate (n/a)."}
      baselines: {type: array, items: {type: string}, description: The methods the exact method is compared with (paired).}
      comparison_rates: {type: array, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, default: [0.80, 0.90, 0.95], description: "The rates at which each correlation is compared with the baselines: a row per statistic, baseline and rate. The correction runs within each family: per domain (the domain; the controls apart), one per rate (with the applications at their rate) and one over the claims' rates."}
      domain:
        type: object
        additionalProperties: false
        required: [families]
        description: "The units the paper's claims are judged on (by default 3-D arm or hand end-points): the synthetic families listed and the recordings whose sheet row has role domain (no config key names a recording)."
        properties:
          families: {type: array, items: {type: string}, description: Names of the synthetic families.}
          lengths: {type: object, additionalProperties: {type: string}, description: "Length checks: {family: sibling}, a family that is the same generator as a family of the domain at another length; reported beside its sibling, never a unit of the domain (a generator counts once)."}
      controls: {type: array, items: {type: string}, description: "Control families: their own table, never in the paper's tallies."}
      flags:
        type: object
        additionalProperties: false
        description: "The rules that flag a recording, stated before the data and read off the sheet's rate and frames: the summary and the regime table say so; the recording keeps its role (only the role excluded leaves it out)."
        default: {}
        properties:
          min_duration_s: {type: number, minimum: 0, default: 10.0, description: "A recording shorter than this (its stretch, else its frames, over its rate) is flagged."}
          min_source_hz: {type: number, minimum: 0, default: 60.0, description: "A recording whose source rate is below this (upsampled to fs) is flagged."}
      roles:
        type: object
        description: "Filled in by the workflow from the recordings sheet (dppla_bench.study.pipeline.config.complete): each recording's role, reason and flags. Not set in a config."
        additionalProperties: {type: object}
      claims:
        type: object
        description: The claims, by id.
        additionalProperties:
          type: object
          additionalProperties: false
          required: [measure, statistic, paper, quote, reading, level, tolerance, rates]
          properties:
            measure: {type: string, description: "The correlation measure (velocity, acceleration, curvature), or segmentation."}
            statistic: {type: string, enum: [pearson, drop, kappa_w], description: "What is judged: Pearson r at every rate, the largest one-step drop of r from a rate of rates, or the weighted kappa of the codings."}
            paper: {type: string, description: What the paper says.}
            quote: {type: string, description: "The paper's words for the level."}
            reading: {type: string, enum: [at_least, band], description: "at_least: at or above level - tolerance; band: within level +- tolerance."}
            level: {type: number, description: "The paper's level."}
            tolerance: {type: number, minimum: 0, description: "Half-width around the level: level - tolerance reproduces, level + tolerance exceeds."}
            rates: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}, minItems: 2, maxItems: 2, description: First and last rate of the claim.}
      applications:
        type: object
        additionalProperties: false
        required: [rate, segmentation, synthesis]
        description: The applications against the baselines, at one stated rate.
        properties:
          rate: {type: number, minimum: 0, exclusiveMaximum: 1, description: The rate (one of rates and of synthesis.rates).}
          segmentation: {type: array, items: {type: string, enum: [kappa_w, f1_target, share_same]}, description: The segmentation statistics compared.}
          synthesis: {type: array, items: {type: string, enum: [joint_rmse_deg, joint_rmse_deg_aligned, endpoint_rmse_targets]}, description: "The synthesis statistics compared (joint_rmse_deg_aligned: the joint error with the IK's configuration switches left out, the primary one)."}
          not_compared: {type: object, default: {}, additionalProperties: {type: array, items: {type: string}}, description: "{statistic: [baseline, ...]}: an application statistic that is no test of the exact method against these baselines (kappa_w against uniform keys: evenly spaced keys make V_Tg K_Tg rank against v kappa, a negative kappa by construction); the pair is left out of the comparisons and its family, and the plan says so."}
  sensitivity:
    type: object
    description: The sensitivity of the primary verdicts to the shipped sweeps (full study only).
    default: {sweeps: [cutoff, noise, differentiation], n_resamples: 0, seeds: 2}
    additionalProperties: false
    properties:
      sweeps: {type: array, items: {type: string, pattern: "^[A-Za-z0-9_-]+$"}, description: "Names of sweeps in config/sweeps/.", default: [cutoff, noise, differentiation]}
      n_resamples: {type: integer, minimum: 0, description: "Bootstrap resamples per correlation (the pooled endpoints need none; a domain of one unit does).", default: 0}
      seeds: {type: [integer, "null"], minimum: 1, description: "The first seeds of each family only (null for all).", default: 2}
  timescale:
    type: object
    description: The acceleration breakpoint as a time-scale law (full study only).
    default: {}
    additionalProperties: false
    properties:
      strokes_s: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, description: Stroke durations (s)., default: [0.4, 0.8, 1.2, 2.0]}
      rates_hz: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, description: Sampling rates (Hz)., default: [60, 120, 240]}
      seeds: {type: array, items: {type: integer, minimum: 0}, minItems: 1, description: Seeds (the same at every condition)., default: [1, 2]}
      duration_s: {type: number, exclusiveMinimum: 0, description: Length of each gesture (s)., default: 40.0}
      noise_mm: {type: number, minimum: 0, description: Measurement noise (mm)., default: 0.5}
      max_cv: {type: number, exclusiveMinimum: 0, description: "The breakpoint in strokes collapses when its coefficient of variation is at most this.", default: 0.25}
      rates: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}, minItems: 2, uniqueItems: true, description: "The law's own grid of compression rates (beyond the study's rates, so that fewer reaches are censored).", default: [0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 0.97, 0.98, 0.99]}
      delta: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "The breakpoint is the first rate whose r is more than this below its plateau.", default: 0.10}
      plateau_rates: {type: integer, minimum: 1, description: "The plateau is the median r of this many of the first rates.", default: 3}
      fall: {type: string, enum: [sustained, first], description: "The breakpoint: the first rate from which r stays below the plateau less delta (sustained), or the first rate below it (first).", default: sustained}
  figures:
    type: object
    description: Figure options.
    default: {rate: 0.80}
    additionalProperties: false
    properties:
      rate:
        type: number
        minimum: 0
        exclusiveMaximum: 1
        description: Compression rate shown in the per-gesture figures (one of rates).
        default: 0.80
  benchmark:
    type: object
    description: Engine benchmark (make bench).
    default: {}
    additionalProperties: false
    properties:
      sizes: {type: array, items: {type: integer, minimum: 16}, description: Sizes for every method and the plain banded DP., default: [1000, 2000, 5000, 10000]}
      large_sizes: {type: array, items: {type: integer, minimum: 16}, description: Sizes for every method but the plain banded DP (hours and tens of GB there); one run each., default: [100000]}
      rates: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}, description: Rates., default: [0.5, 0.8, 0.95]}
      dims: {type: array, items: {type: integer, minimum: 1}, description: Dimensions., default: [3, 6]}
      repeats: {type: integer, minimum: 1, description: Timed runs (median)., default: 3}
      ruptures_sizes: {type: array, items: {type: integer, minimum: 16}, description: Sizes for ruptures.Dynp., default: [240]}
      ruptures_rate: {type: number, minimum: 0, exclusiveMaximum: 1, description: Compression rate of the ruptures.Dynp comparison., default: 0.9}
      wide_sizes: {type: array, items: {type: integer, minimum: 16}, description: "Sizes of the wide runs: the exact method alone, one run each, at the wide_dims.", default: []}
      wide_dims: {type: array, items: {type: integer, minimum: 3, multipleOf: 3}, description: "Dimensions of the wide runs (d / 3 reaches side by side; a whole skeleton of 43 joints is 129).", default: [129]}
      wide_rates: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}, description: Rates of the wide runs., default: [0.9]}
required: [data_dir, fs, seed, rates, methods, filter, differentiation, bootstrap, target_curvature, max_gap_s, plan]
