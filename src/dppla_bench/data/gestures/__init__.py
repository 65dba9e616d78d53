"""Gestures: seeded synthetic ones with exact ground truth, and real recordings.

:class:`Gesture` and its files (:mod:`.base`) are imported with the package; the
generators (:mod:`.synthetic`) and the readers (:mod:`.recordings`) on first use
(PEP 562), so that a job loading a saved gesture imports neither.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from .base import Gesture, load_gesture, save_gesture

if TYPE_CHECKING:  # what static tools see; imported on first use below
    from ._space import TIMINGS
    from ._strokes import SHAPES as DRAWING_SHAPES
    from .recordings import load_recording, read_markers
    from .synthetic import GENERATORS, make_gesture

#: public name -> (the module defining it, its name there), imported on first use
_LAZY = {
    "TIMINGS": ("._space", "TIMINGS"),
    "DRAWING_SHAPES": ("._strokes", "SHAPES"),
    "load_recording": (".recordings", "load_recording"),
    "read_markers": (".recordings", "read_markers"),
    "GENERATORS": (".synthetic", "GENERATORS"),
    "make_gesture": (".synthetic", "make_gesture"),
}

__all__ = [
    "DRAWING_SHAPES",
    "GENERATORS",
    "Gesture",
    "load_gesture",
    "load_recording",
    "make_gesture",
    "read_markers",
    "save_gesture",
    "TIMINGS",
]


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    module, attr = _LAZY[name]
    value = globals()[name] = getattr(import_module(module, __name__), attr)
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
