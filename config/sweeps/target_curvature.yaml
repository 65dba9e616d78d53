description: The target-based curvature of a target from its two gaps (mean) or from the gap after it (next).
parameters:
  target_curvature: [mean, next]
