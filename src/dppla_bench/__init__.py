"""dppla-bench: optimal key postures ("targets") of motion trajectories.

Public API
----------
budget, select_targets, interpolation_error, lower_bound, METHODS
kinematics, target_kinematics
make_gesture, load_recording, Gesture, preprocess
"""

from .errors import DpplaError, GapError, InputError, RecordingError
from .kinematics import kinematics, target_kinematics
from .selection import METHODS, budget, interpolation_error, lower_bound, select_targets

__version__ = "0.1.0"

__all__ = [
    "METHODS",
    "DpplaError",
    "GapError",
    "InputError",
    "RecordingError",
    "budget",
    "interpolation_error",
    "kinematics",
    "lower_bound",
    "select_targets",
    "target_kinematics",
]
