"""Tests of quatbook.scenes.rodrigues: the drawn vectors are the lecture's."""

import numpy as np

import quatbook as qb
from quatbook.scenes import rodrigues

ATOL = 1e-12


def test_rodrigues_geometry_matches_the_formula():
    rng = np.random.default_rng(5)
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    r = rng.normal(size=3)
    theta = 1.3
    g = rodrigues.rodrigues_geometry(n, r, theta)
    expected = (1 - np.cos(theta)) * np.dot(r, n) * n + r * np.cos(theta) + np.cross(n, r) * np.sin(theta)
    np.testing.assert_allclose(g["r_rotated"], expected, atol=ATOL)
    np.testing.assert_allclose(g["r1"] + g["r2"], r, atol=ATOL)
    assert abs(np.dot(g["r2"], n)) < ATOL
    assert abs(np.dot(g["n_x_r"], g["r2"])) < ATOL


def test_rodrigues_arc_stays_on_the_circle_and_ends_at_the_image():
    g = rodrigues.rodrigues_geometry((1, 1, 0), (0.3, -0.2, 0.9), 2.0)
    arc = g["arc"]
    np.testing.assert_allclose(arc[0], g["r"], atol=ATOL)
    np.testing.assert_allclose(arc[-1], g["r_rotated"], atol=ATOL)
    np.testing.assert_allclose(arc @ g["n"], np.dot(g["r"], g["n"]), atol=ATOL)
    radius = np.linalg.norm(arc - np.outer(arc @ g["n"], g["n"]), axis=1)
    np.testing.assert_allclose(radius, np.linalg.norm(g["r2"]), atol=ATOL)


def test_rodrigues_scene_draws_the_rotated_vector_at_the_image():
    p = rodrigues.build_rodrigues()
    g = rodrigues.rodrigues_geometry(rodrigues.DEFAULTS["axis"], rodrigues.DEFAULTS["r"],
                                     rodrigues.DEFAULTS["angle"])
    points = p.actors["r_rotated"].mapper.dataset.points
    tip = points[np.argmax(points @ g["r_rotated"])]
    np.testing.assert_allclose(tip, g["r_rotated"], atol=1e-5)
    p.close()
