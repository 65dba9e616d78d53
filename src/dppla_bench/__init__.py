"""dppla-bench: optimal key postures ("targets") of motion trajectories.

Public API
----------
Selection: ``budget``, ``select_targets`` (by count or error bound, for every curve),
``interpolation_error``, ``lower_bound``, ``METHODS``.
Reconstruction: ``reconstruct`` (linear, Bezier, Hermite), ``stored_floats``.
Kinematics: ``kinematics``, ``target_kinematics``.
Gestures: ``make_gesture``, ``load_recording``, ``read_markers``, ``Gesture``.
Preprocessing: ``fill_gaps``, ``resample``, ``lowpass``.
Errors: ``DpplaError`` and its subclasses.

The names are imported on first use (PEP 562), so that ``import dppla_bench`` (and a
workflow job importing one module of it) costs only what is used: ``db.select_targets``
and ``from dppla_bench import select_targets`` work as plain imports.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from .errors import DpplaError, GapError, InputError, RecordingError

if TYPE_CHECKING:  # what static tools see; imported on first use below
    from .data.gestures import Gesture, load_recording, make_gesture, read_markers
    from .signals.kinematics import kinematics, target_kinematics
    from .signals.preprocess import fill_gaps, lowpass, resample
    from .keys.reconstruct import reconstruct, stored_floats
    from .keys.selection import METHODS, budget, interpolation_error, lower_bound, select_targets

__version__ = "0.1.0"

#: public name -> the module defining it (imported on first use)
_LAZY = {
    **dict.fromkeys(("Gesture", "load_recording", "make_gesture", "read_markers"), ".data.gestures"),
    **dict.fromkeys(("kinematics", "target_kinematics"), ".signals.kinematics"),
    **dict.fromkeys(("fill_gaps", "lowpass", "resample"), ".signals.preprocess"),
    **dict.fromkeys(("reconstruct", "stored_floats"), ".keys.reconstruct"),
    **dict.fromkeys(("METHODS", "budget", "interpolation_error", "lower_bound", "select_targets"),
                    ".keys.selection"),
}
#: the packages and modules below, attributes of the package (``db.methods``) without an import
_SUBMODULES = ("cli", "compression", "data", "errors", "figures", "keys", "methods", "signals", "study",
               "utils")

__all__ = [
    "METHODS",
    "DpplaError",
    "GapError",
    "Gesture",
    "InputError",
    "RecordingError",
    "budget",
    "fill_gaps",
    "interpolation_error",
    "kinematics",
    "load_recording",
    "lowpass",
    "lower_bound",
    "make_gesture",
    "read_markers",
    "reconstruct",
    "resample",
    "select_targets",
    "stored_floats",
    "target_kinematics",
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
    elif name in _SUBMODULES:
        value = import_module(f".{name}", __name__)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__) | set(_SUBMODULES))
