"""The package's one set of rotation helpers, against scipy's."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from dppla_bench.data.synthesis import axis_rotation, axis_rotations, exp_map, rotation_between, rotvec


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_axis_rotations_are_scipys(axis):
    angles = np.linspace(-3.0, 3.0, 13)
    want = Rotation.from_euler("xyz"[axis], angles[:, None]).as_matrix()
    assert np.allclose(axis_rotations(axis, angles), want, atol=1e-15)
    assert np.allclose(axis_rotation(axis, 0.3), Rotation.from_euler("xyz"[axis], 0.3).as_matrix())


def test_exp_map_and_rotvec_are_inverse_and_scipys(rng):
    for r in rng.normal(size=(50, 3)) * np.array([[0.5], [1.0], [2.0], [3.0], [1e-8]] * 10):
        R = exp_map(r)
        assert np.allclose(R, Rotation.from_rotvec(r).as_matrix(), atol=1e-12)
        if np.linalg.norm(r) < np.pi - 1e-6:
            assert np.allclose(rotvec(R), r, atol=1e-9)
    half = exp_map(np.array([0.0, np.pi, 0.0]))  # a half turn: the axis from the diagonal
    assert np.allclose(exp_map(rotvec(half)), half, atol=1e-9)


def test_rotation_between_takes_one_direction_onto_the_other(rng):
    for u, v in rng.normal(size=(20, 2, 3)):
        R, deg = rotation_between(u, v)
        assert np.allclose(R @ (u / np.linalg.norm(u)), v / np.linalg.norm(v), atol=1e-12)
        assert np.isclose(np.linalg.det(R), 1.0) and np.allclose(R @ R.T, np.eye(3), atol=1e-12)
        cos = u @ v / np.linalg.norm(u) / np.linalg.norm(v)
        assert np.isclose(deg, np.degrees(np.arccos(np.clip(cos, -1, 1))))
    for u in ([1.0, 0, 0], [0, 0, 2.0], [0.3, -0.4, 0.5]):  # opposite: a half turn that maps u onto -u
        R, deg = rotation_between(u, -np.asarray(u))
        assert deg == 180.0 and np.allclose(R @ u, -np.asarray(u)) and np.isclose(np.linalg.det(R), 1.0)


@pytest.mark.parametrize("call", [
    lambda: axis_rotation(3, 0.1), lambda: axis_rotation(True, 0.1), lambda: axis_rotation(0, float("nan")),
    lambda: axis_rotations(1, np.zeros((2, 2))), lambda: axis_rotations(-1, np.zeros(2)),
    lambda: exp_map([0.1, 0.2]), lambda: exp_map([np.inf, 0, 0]), lambda: rotvec(np.eye(2)),
])
def test_bad_rotation_input_is_a_named_error(call):
    """The public wrappers check what the private kernels would misread or crash on."""
    from dppla_bench import InputError

    with pytest.raises(InputError, match="axis|angle|r must|R must"):
        call()
