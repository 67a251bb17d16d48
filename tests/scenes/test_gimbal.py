"""Tests of quatbook.scenes.gimbal: the rings are where the lecture's Euler angles put them."""

import numpy as np

import quatbook as qb
from quatbook.scenes import gimbal

ATOL = 1e-12


def _plane_normal(points):
    centred = points - points.mean(axis=0)
    return np.linalg.svd(centred)[2][-1]


def _out_of_plane(points):
    centred = points - points.mean(axis=0)
    return np.linalg.svd(centred, compute_uv=False)[-1] / np.sqrt(len(points))


def test_gimbal_locked_outer_and_middle_rings_are_coplanar():
    circles = gimbal.ring_circles(gimbal.LOCK_ANGLES)
    both = np.concatenate([circles["outer"], circles["middle"]])
    assert _out_of_plane(both) < 1e-12


def test_gimbal_general_rings_are_not_coplanar():
    circles = gimbal.ring_circles(gimbal.GENERAL_ANGLES)
    for a, b in (("outer", "middle"), ("middle", "inner"), ("outer", "inner")):
        assert _out_of_plane(np.concatenate([circles[a], circles[b]])) > 0.1, (a, b)


def test_gimbal_each_ring_is_a_planar_circle_with_the_computed_normal():
    circles = gimbal.ring_circles(gimbal.GENERAL_ANGLES)
    normals = gimbal.ring_normals(gimbal.GENERAL_ANGLES)
    for ring, pts in circles.items():
        np.testing.assert_allclose(np.linalg.norm(pts, axis=1), gimbal.RADII[ring], atol=ATOL)
        np.testing.assert_allclose(pts @ normals[ring], 0.0, atol=ATOL)


def test_gimbal_drawn_ring_tubes_are_coplanar_at_lock():
    p = gimbal.build_gimbal_lock()
    outer = np.asarray(p.actors["ring-outer"].mapper.dataset.points)
    middle = np.asarray(p.actors["ring-middle"].mapper.dataset.points)
    n_outer, n_middle = _plane_normal(outer), _plane_normal(middle)
    assert abs(abs(n_outer @ n_middle) - 1) < 1e-6
    assert abs((outer.mean(axis=0) - middle.mean(axis=0)) @ n_outer) < 1e-6
    p.close()


def test_gimbal_body_in_the_inner_ring_has_the_euler_orientation():
    angles = gimbal.GENERAL_ANGLES
    inner = gimbal.ring_orientations(angles)["inner"]
    assert qb.angle_between(inner, qb.from_euler("lecture", angles)) < 1e-12
    m = qb.as_matrix(inner)
    a, b, g = angles
    lecture = (np.array([[np.cos(a), np.sin(a), 0], [-np.sin(a), np.cos(a), 0], [0, 0, 1]])
               @ np.array([[np.cos(b), 0, -np.sin(b)], [0, 1, 0], [np.sin(b), 0, np.cos(b)]])
               @ np.array([[1, 0, 0], [0, np.cos(g), np.sin(g)], [0, -np.sin(g), np.cos(g)]]))
    np.testing.assert_allclose(m, lecture, atol=1e-12)


def test_gimbal_lost_freedom_paths_coincide_at_lock_and_differ_elsewhere():
    locked = gimbal.freedom_paths(gimbal.LOCK_ANGLES)
    np.testing.assert_allclose(locked["alpha"], locked["gamma"], atol=1e-12)
    free = gimbal.freedom_paths(gimbal.GENERAL_ANGLES)
    assert np.abs(free["alpha"] - free["gamma"]).max() > 0.05
    assert np.ptp(locked["alpha"], axis=0).max() > 0.1  # the tip does move
