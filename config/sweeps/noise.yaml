description: Noise added to the synthetic gestures (standard deviation per coordinate, mm); recordings are unchanged.
parameters:
  synthetic_noise_mm: [0.0, 0.5, 1.0, 2.0, 4.0]
