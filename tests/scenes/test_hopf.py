"""Tests of quatbook.scenes.hopf: each drawn fibre is a circle over its base point."""

import numpy as np

import quatbook as qb
from quatbook.scenes import hopf

ATOL = 1e-10


def _circle_residual(x):
    """Distance of the points x (n, 3) from the best circle through them (plane + sphere fit)."""
    c = x.mean(axis=0)
    u, s, vt = np.linalg.svd(x - c)
    normal = vt[-1]
    planar = np.abs((x - c) @ normal).max()
    # Circle in the plane: fit |p - m|^2 = r^2 by linear least squares.
    a, b = vt[0], vt[1]
    xy = np.stack([(x - c) @ a, (x - c) @ b], axis=1)
    design = np.column_stack([2 * xy, np.ones(len(xy))])
    rhs = (xy ** 2).sum(axis=1)
    sol = np.linalg.lstsq(design, rhs, rcond=None)[0]
    r = np.sqrt(sol[2] + sol[0] ** 2 + sol[1] ** 2)
    radial = np.abs(np.linalg.norm(xy - sol[:2], axis=1) - r).max()
    return max(planar, radial), r


def test_hopf_fibres_map_to_their_base_point():
    for b, _, _ in hopf.base_points():
        q, _ = hopf.fibre_points(b)
        np.testing.assert_allclose(qb.hopf(q), np.broadcast_to(b, (len(q), 3)), atol=ATOL)
        np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=ATOL)


def test_hopf_fibres_are_circles_in_s3_and_in_projection():
    for b, _, group in hopf.base_points():
        q, x = hopf.fibre_points(b)
        # In S^3: a great circle, i.e. in a 2-plane through the origin.
        assert np.linalg.svd(q, compute_uv=False)[2] < ATOL
        if group == "axis":
            # Through the pole -1 the projection is a straight line.
            assert np.linalg.svd(x - x.mean(axis=0), compute_uv=False)[1] < 1e-9
        else:
            residual, r = _circle_residual(x)
            assert residual < 1e-9 and r > 0.1, group


def test_hopf_drawn_fibres_follow_the_projected_fibres():
    p = hopf.build_hopf_fibration()
    for i, (b, _, group) in enumerate(hopf.base_points()):
        tube = np.asarray(p.actors[f"fibre-{i}"].mapper.dataset.points)
        _, x = hopf.fibre_points(b, 96)
        # Every tube vertex lies at the tube's radius from a vertex of the fibre's polyline.
        d = np.linalg.norm(tube[:, None, :] - x[None, :, :], axis=2).min(axis=1)
        radius = 0.035 if group == "pole" else 0.025
        assert np.abs(d - radius).max() < 1e-5, group
    p.close()


def test_hopf_two_fibres_are_linked():
    """Linking number of two fibres (Gauss integral, discretised) is ±1."""
    pts = hopf.base_points()
    _, a = hopf.fibre_points(pts[3][0], 400)
    _, b = hopf.fibre_points(pts[10][0], 400)
    da = np.roll(a, -1, axis=0) - a
    db = np.roll(b, -1, axis=0) - b
    ma = a + da / 2
    mb = b + db / 2
    r = ma[:, None, :] - mb[None, :, :]
    integrand = np.einsum("ijk,ijk->ij", np.cross(da[:, None, :], db[None, :, :]), r)
    lk = (integrand / np.linalg.norm(r, axis=2) ** 3).sum() / (4 * np.pi)
    assert abs(abs(lk) - 1) < 0.05
