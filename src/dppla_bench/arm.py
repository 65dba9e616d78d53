"""A human arm chain: forward kinematics (used by the joint-space gesture and IK).

Shoulder 3 DOF (flexion about y, abduction about x, rotation about z), elbow
1 DOF (flexion), forearm rotation 1 DOF and wrist 2 DOF (flexion, deviation).
The shoulder is the origin; at zero angles the arm hangs along ``-z``.
Segment lengths and joint limits are parameters (defaults: a 50th-percentile adult).
"""

from dataclasses import dataclass, field

import numpy as np


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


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
    def reach(self):
        return self.upper_arm + self.forearm

    def joints(self, q):
        """Elbow, wrist and hand positions for joint angles ``q`` (..., 4 or 7).

        Returns an array (..., 3, 3): rows elbow, wrist, hand.
        """
        q = np.asarray(q, dtype=float)
        Rs = _ry(-q[..., 0]) @ _rx(q[..., 1]) @ _rz(q[..., 2])
        Re = Rs @ _ry(-q[..., 3])
        down = np.array([0.0, 0.0, -1.0])
        elbow = self.upper_arm * (Rs @ down)
        wrist = elbow + self.forearm * (Re @ down)
        if q.shape[-1] >= 7:
            Rw = Re @ _rz(q[..., 4]) @ _ry(-q[..., 5]) @ _rx(q[..., 6])
        else:
            Rw = Re
        hand = wrist + self.hand * (Rw @ down)
        return np.stack([elbow, wrist, hand], axis=-2)
