"""A human arm chain and its forward kinematics (the numba kernels: :mod:`._chain`).

Shoulder 3 DOF (flexion about -y, abduction about x, rotation about z), elbow
1 DOF (flexion about -y), forearm rotation 1 DOF (z) and wrist 2 DOF (flexion
about -y, deviation about x). The shoulder is the origin; at zero angles the arm
hangs along ``-z``. Segment lengths and joint limits are parameters (defaults: a
50th-percentile adult).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ._chain import chains


@dataclass
class Arm:
    """Segment lengths (m) and joint limits (rad) of the arm chain."""

    upper_arm: float = 0.30
    forearm: float = 0.26
    hand: float = 0.08
    lower: np.ndarray = field(
        default_factory=lambda: np.radians([-60.0, -30.0, -90.0, 0.0, -90.0, -70.0, -30.0])
    )
    upper: np.ndarray = field(
        default_factory=lambda: np.radians([180.0, 120.0, 90.0, 150.0, 90.0, 70.0, 30.0])
    )

    @property
    def reach(self) -> float:
        """Shoulder-to-wrist length, the farthest the wrist gets (m)."""
        return self.upper_arm + self.forearm

    @property
    def lengths(self) -> np.ndarray:
        """Upper arm, forearm and hand lengths (m)."""
        return np.array([self.upper_arm, self.forearm, self.hand])

    def joints(self, q: npt.ArrayLike) -> np.ndarray:
        """Elbow, wrist and hand positions for joint angles ``q`` (..., 4 or 7).

        Returns
        -------
        array (..., 3, 3)
            Rows elbow, wrist, hand.
        """
        q = np.asarray(q, dtype=float)
        flat = np.ascontiguousarray(q.reshape(-1, q.shape[-1]))
        return chains(flat, self.lengths).reshape(q.shape[:-1] + (3, 3))
