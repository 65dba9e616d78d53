"""What the synthetic generators share: the arm's workspace and the timing options."""

import numpy as np

from ..errors import InputError

#: reach workspace in the shoulder frame (m): centre and half-extent of a box
WORKSPACE_CENTRE = np.array([0.35, -0.10, -0.05])
WORKSPACE_HALF = np.array([0.15, 0.20, 0.20])

#: how a path is traversed: as generated, or at constant speed within each stroke
TIMINGS = ("natural", "constant_speed")


def check_timing(timing: str) -> str:
    """The timing option, or an InputError naming the known ones."""
    if timing not in TIMINGS:
        raise InputError(f"timing must be one of {TIMINGS}; got {timing!r}")
    return timing
