"""Synthesis from targets: one arm model (rotations, forward kinematics, IK).

``rotations`` defines every rotation matrix of the package, ``arm`` the chain and
its forward kinematics, ``_ik`` the damped-least-squares kernels, and ``solver``
the IK solver, the configuration-switch detector and the synthesis of a trajectory
from its targets (how the joint error is kept fair: ``solver``'s docstring).
"""

from .arm import Arm
from ..geometry import axis_rotation, axis_rotations, exp_map, rotation_between, rotvec
from .solver import IKSolver, align_rotation, configuration_switches, fit_scale, interpolate, synthesise

__all__ = ["Arm", "IKSolver", "align_rotation", "axis_rotation", "axis_rotations", "configuration_switches", "exp_map",
           "fit_scale", "interpolate", "rotation_between", "rotvec", "synthesise"]
