"""Data: where trajectories come from.

Synthetic gestures with exact derivatives and the recording readers
(:mod:`.gestures`), the shared rotations (:mod:`.geometry`) and the arm model and
inverse kinematics (:mod:`.synthesis`). The layer stands below :mod:`dppla_bench.keys`:
the keys' exports live in :mod:`dppla_bench.keys.export` and the compression peers in
:mod:`dppla_bench.compression.peers`.
"""

from .interop import (as_array, as_gesture, from_kineticstoolkit, from_pyomeca,  # noqa: F401
                      to_kineticstoolkit, to_pyomeca)
