"""Tests of quatbook.scenes.interpolation: SLERP's markers are even, NLERP's are not."""

import numpy as np

import quatbook as qb
from quatbook.scenes import interpolation as scene

ATOL = 1e-10
#: Relative spread of NLERP's step angles for the book's 160° example; well above rounding.
MIN_NLERP_SPREAD = 0.05


def _marker_centres(plotter, name, count):
    pts = np.asarray(plotter.actors[name].mapper.dataset.points).reshape(count, -1, 3)
    return pts.mean(axis=1)


def test_slerp_markers_equally_spaced_in_angle_and_nlerp_not():
    g = scene.slerp_nlerp_geometry()
    slerp_steps = qb.angle_between(g["slerp"][:-1], g["slerp"][1:])
    nlerp_steps = qb.angle_between(g["nlerp"][:-1], g["nlerp"][1:])
    np.testing.assert_allclose(slerp_steps, slerp_steps.mean(), atol=ATOL)
    assert np.ptp(nlerp_steps) / nlerp_steps.mean() > MIN_NLERP_SPREAD
    # NLERP is fastest in the middle of the arc.
    assert nlerp_steps[len(nlerp_steps) // 2] > nlerp_steps[0]


def test_slerp_and_nlerp_trace_the_same_rotations():
    g = scene.slerp_nlerp_geometry()
    fine = np.linspace(0, 1, 2001)
    path = scene.nose(qb.slerp(scene.Q0, scene.Q1, fine))
    d = np.linalg.norm(g["nlerp_nose"][:, None] - path[None], axis=2).min(axis=1)
    assert d.max() < 2e-3


def test_slerp_drawn_markers_equally_spaced_on_the_sphere_and_nlerp_not():
    p = scene.build_slerp_vs_nlerp()
    n = scene.N_STEPS + 1
    slerp = _marker_centres(p, "slerp-markers", n) - scene.SPHERE_CENTRE
    nlerp = _marker_centres(p, "nlerp-markers", n) - scene.SPHERE_CENTRE
    # The nose turns about a fixed axis at a constant rate, so equal angles give equal chords.
    chords = np.linalg.norm(np.diff(slerp, axis=0), axis=1)
    np.testing.assert_allclose(chords, chords.mean(), rtol=1e-4)
    nchords = np.linalg.norm(np.diff(nlerp / np.linalg.norm(nlerp, axis=1, keepdims=True), axis=0), axis=1)
    assert np.ptp(nchords) / nchords.mean() > MIN_NLERP_SPREAD
    p.close()


def test_plane_markers_slerp_even_on_the_arc_nlerp_radial_from_the_chord():
    g = scene.slerp_nlerp_geometry()
    angles = np.unwrap(np.arctan2(g["slerp_xy"][:, 1], g["slerp_xy"][:, 0]))
    np.testing.assert_allclose(np.diff(angles), np.diff(angles).mean(), atol=ATOL)
    # NLERP's point is LERP's point pushed out to the unit circle.
    lerp = g["lerp_xy"]
    np.testing.assert_allclose(g["nlerp_xy"], lerp / np.linalg.norm(lerp, axis=1, keepdims=True),
                               atol=ATOL)
    np.testing.assert_allclose(np.linalg.norm(g["slerp_xy"], axis=1), 1.0, atol=ATOL)


def test_short_and_long_arcs_end_in_one_pose_with_different_lengths():
    g = scene.short_long_geometry()
    np.testing.assert_allclose(g["short_nose"][-1], g["long_nose"][-1], atol=ATOL)
    np.testing.assert_allclose(g["long"][-1], -g["q1"], atol=ATOL)
    short_len = np.linalg.norm(np.diff(g["short"], axis=0), axis=1).sum()
    long_len = np.linalg.norm(np.diff(g["long"], axis=0), axis=1).sum()
    theta = np.arccos(np.dot(scene.Q0, g["q1"]))
    np.testing.assert_allclose(short_len, theta, rtol=1e-3)
    np.testing.assert_allclose(long_len, np.pi - theta, rtol=1e-3)
    assert long_len > short_len


def _turn_at_knots(nose_path, per_segment):
    """Angle between the incoming and outgoing tangents at each inner knot."""
    out = []
    for k in range(per_segment, len(nose_path) - 1, per_segment):
        a = nose_path[k] - nose_path[k - 1]
        b = nose_path[k + 1] - nose_path[k]
        out.append(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))
    return np.array(out)


def test_sequence_piecewise_has_kinks_at_the_keys_and_the_spline_does_not():
    per = 400
    g = scene.sequence_geometry(per_segment=per)
    kinks = _turn_at_knots(g["piecewise_nose"], per)
    smooth = _turn_at_knots(g["spline_nose"], per)
    assert kinks.min() > 0.1
    assert smooth.max() < 0.02
    np.testing.assert_allclose(g["spline_nose"][::per], g["key_nose"], atol=1e-9)
    np.testing.assert_allclose(g["piecewise_nose"][::per], g["key_nose"], atol=1e-9)
