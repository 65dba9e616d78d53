description: Cut-off of the zero-phase low-pass applied to every gesture before anything else.
parameters:
  filter.cutoff_hz: [6.0, 8.0, 10.0, 12.0, 14.0]
