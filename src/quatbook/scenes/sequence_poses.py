"""A sequence of key poses interpolated by piecewise SLERP and by the C¹ squad spline, full poses shown.

The curves are drawn as the paths of the body's nose direction on the unit
sphere S², which alone does not fix the pose (a roll about the nose does not
move it); small faded copies of the body along the spline show the full pose
at equal steps of t. The geometry is that of
:func:`quatbook.scenes.interpolation.sequence_geometry`.

Where the keys ask for a sharp change of direction, the spline makes a
tight, smooth turn and piecewise SLERP a corner: :func:`turning_per_step`
measures the difference (a corner keeps its angle however finely the curve is
sampled; a smooth turn's angle per step shrinks with the step).
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import quatbook as qb

from ._text import N_, _
from ._render import PALETTE, add_body, add_label, add_points, add_polyline, new_plotter
from .interpolation import KEYS, NLERP_COLOR, SLERP_COLOR, nose

__all__ = ["turning_per_step", "spline_poses", "build_sequence_poses", "LEGEND", "POSES_PER_SEGMENT"]

#: Faded copies of the body along the spline, per segment between keys.
POSES_PER_SEGMENT = 3

LEGEND = (
    (N_("piecewise SLERP: the nose's path (corners at the keys)"), NLERP_COLOR),
    (N_("squad spline: the nose's path (no corners)"), SLERP_COLOR),
    (N_("key poses q₀ … q₄"), PALETTE["black"]),
    (N_("faded: the body's full pose along the spline at equal steps of t"), PALETTE["grey"]),
)


def turning_per_step(curve, keys=KEYS, per_segment=48):
    """Largest angle (degrees) between successive steps of the nose's path, and where it is.

    Parameters
    ----------
    curve : callable
        ``curve(keys, t) -> quaternions``, e.g. :func:`quatbook.spline`.
    keys : array_like, shape (n, 4)
        Key poses.
    per_segment : int, optional
        Samples per segment between keys.

    Returns
    -------
    tuple of (float, float)
        ``(angle in degrees, t at which it occurs)``.

    Examples
    --------
    >>> a48, _ = turning_per_step(qb.piecewise_slerp)
    >>> a480, _ = turning_per_step(qb.piecewise_slerp, per_segment=480)
    >>> bool(abs(a48 - a480) < 0.1)
    True
    """
    keys = np.asarray(keys, dtype=float)
    t = np.linspace(0.0, len(keys) - 1, per_segment * (len(keys) - 1) + 1)
    x = nose(curve(keys, t))
    d = np.diff(x, axis=0)
    cosine = np.einsum("ij,ij->i", d[:-1], d[1:]) / (
        np.linalg.norm(d[:-1], axis=1) * np.linalg.norm(d[1:], axis=1))
    turn = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    k = int(np.argmax(turn))
    return float(turn[k]), float(t[k + 1])


def spline_poses(keys=KEYS, per_segment=POSES_PER_SEGMENT):
    """The spline's orientations at equal steps of t, keys excluded: ``(t, q)``."""
    keys = np.asarray(keys, dtype=float)
    t = np.linspace(0.0, len(keys) - 1, per_segment * (len(keys) - 1) + 1)
    t = t[np.abs(t - np.round(t)) > 1e-9]
    return t, qb.spline(keys, t)


def build_sequence_poses(keys=KEYS):
    """The nose paths of both curves on S², the key poses and faded poses along the spline.

    Returns
    -------
    pyvista.Plotter
        Actors ``piecewise-nose``, ``spline-nose``, ``keys``, ``key-<i>-*``
        and ``pose-<j>-*`` (the faded poses of :func:`spline_poses`).
    """
    from .interpolation import sequence_geometry

    g = sequence_geometry(keys)
    p = new_plotter()
    sphere = pv.Sphere(radius=0.985, theta_resolution=48, phi_resolution=32)
    p.add_mesh(sphere, color=PALETTE["light"], opacity=0.35, name="sphere", smooth_shading=True)
    add_polyline(p, 1.0 * g["piecewise_nose"], NLERP_COLOR, radius=0.02, name="piecewise-nose")
    add_polyline(p, 1.03 * g["spline_nose"], SLERP_COLOR, radius=0.02, name="spline-nose")
    add_points(p, 1.02 * g["key_nose"], PALETTE["black"], radius=0.05, name="keys")
    for i, (q, tip) in enumerate(zip(np.asarray(keys), g["key_nose"])):
        add_body(p, q, offset=1.55 * tip, scale=0.42, name=f"key-{i}")
        add_label(p, 1.95 * tip, f"q{'₀₁₂₃₄₅₆₇₈₉'[i]}", PALETTE["black"], font_size=26)
    grey = {"fuselage": PALETTE["grey"], "wings": PALETTE["grey"], "fin": PALETTE["vermillion"]}
    for j, q in enumerate(spline_poses(keys)[1]):
        add_body(p, q, offset=1.3 * nose(q), scale=0.26, name=f"pose-{j}", opacity=0.55,
                 colors=grey)
    p.camera_position = [(0.0, 4.6, 4.4), (0.0, 0.1, -0.45), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.0)
    return p
