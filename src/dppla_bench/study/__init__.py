"""The study's stages as functions with explicit keyword arguments.

The workflow's scripts are thin adapters: each unpacks ``snakemake.params`` and
``snakemake.input`` and calls one of these.

Four layers, each importing only those below it:

- :mod:`.science` and :mod:`.claims`: the science of one gesture (gestures ->
  kinematics -> targets -> correlations -> applications) and the plan with its
  statistics and verdicts;
- :mod:`.pipeline`: the workflow's plumbing (config, sheet, stages, runs, sweeps, tables);
- :mod:`.analyses`: across gestures and configs (sensitivity, time-scale law,
  compression summary);
- :mod:`.reporting`: summary, judge, README numbers, report, plots, benchmarks and the paper.

The names below are imported on first use (PEP 562): a workflow job importing one
stage's module does not import every stage's science.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # what static tools see; imported on first use below
    from .science.segmentation import gesture_row, segment_gesture
    from .science.synthesis import synthesise_gesture
    from .science.correlations import analyse_gesture, error_table, timing_table
    from .science.gestures import build_gesture, gesture_entries
    from .science.kinematics import (
        GestureKinematics, choose_differentiation, estimate_kinematics, evaluate_differentiation,
    )
    from .pipeline.tables import concat_csv, write_csv
    from .science.targets import TargetSweep, figure_targets, load_sweeps, method_options, run_method

#: public name -> the module defining it (imported on first use)
_LAZY = {
    **dict.fromkeys(("gesture_row", "segment_gesture"), ".science.segmentation"),
    "synthesise_gesture": ".science.synthesis",
    **dict.fromkeys(("analyse_gesture", "error_table", "timing_table"), ".science.correlations"),
    **dict.fromkeys(("build_gesture", "gesture_entries"), ".science.gestures"),
    **dict.fromkeys(("GestureKinematics", "choose_differentiation", "estimate_kinematics",
                     "evaluate_differentiation"), ".science.kinematics"),
    **dict.fromkeys(("concat_csv", "write_csv"), ".pipeline.tables"),
    **dict.fromkeys(("TargetSweep", "figure_targets", "load_sweeps", "method_options", "run_method"),
                    ".science.targets"),
}

__all__ = [
    "GestureKinematics", "TargetSweep", "analyse_gesture", "build_gesture", "choose_differentiation",
    "concat_csv", "error_table",
    "estimate_kinematics", "evaluate_differentiation", "figure_targets", "gesture_entries", "gesture_row",
    "load_sweeps", "method_options",
    "run_method", "segment_gesture", "synthesise_gesture",
    "timing_table", "write_csv",
]


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = globals()[name] = getattr(import_module(_LAZY[name], __name__), name)
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
