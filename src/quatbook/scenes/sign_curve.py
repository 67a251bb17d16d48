"""A quaternion curve with and without consistent signs: the four components of a tumbling body's orientation.

A program that stores orientations as matrices (or reads them from a sensor) and converts each sample
to a quaternion gets one of ±q per sample; with the canonical choice ``w >= 0``
(:func:`quatbook.canonical`), the curve jumps to the antipode whenever the true path crosses ``w = 0``.
:func:`quatbook.sign_consistent` puts each sample in the hemisphere of its predecessor, and the curve
is continuous again; both curves are the same rotations.

The figure is a 2D chart (matplotlib, a dependency of pyvista), so it is not a 3D scene of the registry:
a chapter shows it with ``plot_sign_consistency()`` in a figure cell.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ._text import N_, _
from ._render import PALETTE

__all__ = ["tumbling_motion", "sign_curves", "plot_sign_consistency", "sign_consistency_image", "JUMP"]

#: A step between consecutive samples longer than this (in R^4) is a jump to the antipode.
JUMP = 1.0
_COMPONENTS = (("w", PALETTE["black"]), ("x", PALETTE["vermillion"]), ("y", PALETTE["green"]),
               ("z", PALETTE["blue"]))


def tumbling_motion(n=240):
    """A body tumbling for 5 s: turns of 540° about an axis that itself swings round, sampled n times.

    Returns
    -------
    t : numpy.ndarray, shape (n,)
        Times in seconds.
    q : numpy.ndarray, shape (n, 4)
        The continuous quaternion path ``from_axis_angle(axis(t), 3π t/5) · from_axis_angle(e_z, 0.8 t)``.

    Examples
    --------
    >>> t, q = tumbling_motion(5)
    >>> bool(np.allclose(np.linalg.norm(q, axis=1), 1))
    True
    """
    t = np.linspace(0.0, 5.0, n)
    axis = np.stack([np.cos(0.5 * t), np.sin(0.5 * t), np.full_like(t, 0.6)], axis=-1)
    spin = qb.from_axis_angle(axis, 3 * np.pi * t / 5)
    return t, qb.multiply(spin, qb.from_axis_angle([0.0, 0.0, 1.0], 0.8 * t))


def sign_curves(n=240):
    """The motion as a program reads it back from matrices, raw and made sign-consistent.

    Returns
    -------
    dict
        ``t``; ``raw``: ``canonical(from_matrix(as_matrix(q)))`` per sample (w >= 0, jumps);
        ``consistent``: ``sign_consistent(raw)``.
    """
    t, q = tumbling_motion(n)
    raw = qb.canonical(qb.from_matrix(qb.as_matrix(q)))
    return {"t": t, "raw": raw, "consistent": qb.sign_consistent(raw)}


def plot_sign_consistency(n=240):
    """Two panels of the four components against time: as read (jumps), and sign-consistent.

    Returns
    -------
    matplotlib.figure.Figure
        Axes 0 (raw) and 1 (sign-consistent), each with one line per component, labelled w, x, y, z;
        a jump is drawn as a break in the line (NaN), not as a vertical stroke.
    """
    from matplotlib.figure import Figure

    g = sign_curves(n)
    fig = Figure(figsize=(9.6, 4.2), dpi=100, layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    for ax, key, title in ((axes[0], "raw", _("as read back, w ≥ 0 (jumps to −q)")),
                           (axes[1], "consistent", _("sign-consistent"))):
        q = g[key]
        jumps = np.flatnonzero(np.linalg.norm(np.diff(q, axis=0), axis=1) > JUMP) + 1
        tt = np.insert(g["t"], jumps, np.nan)
        for k, (name, colour) in enumerate(_COMPONENTS):
            ax.plot(tt, np.insert(q[:, k], jumps, np.nan), color=colour, lw=2, label=name)
        for j in jumps:
            ax.axvline(g["t"][j], color=PALETTE["grey"], lw=0.8, ls=":")
        ax.set_title(title)
        ax.set_xlabel(_("time t (s)"))
        ax.set_ylim(-1.05, 1.05)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(_("component of q(t)"))
    fig.legend(*axes[1].get_legend_handles_labels(), loc="outside lower center", ncols=4, frameon=False)
    return fig


def sign_consistency_image(n=240):
    """The figure of :func:`plot_sign_consistency` as a PNG for a notebook cell (``IPython.display.Image``)."""
    import io

    from IPython.display import Image

    from PIL import Image as PILImage

    buffer = io.BytesIO()
    plot_sign_consistency(n).savefig(buffer, format="png", dpi=100)
    # a line chart of a few colours: a 256-colour palette keeps it crisp at a third of the size
    with PILImage.open(io.BytesIO(buffer.getvalue())) as chart:
        palette = chart.convert("RGB").quantize(colors=256, method=PILImage.Quantize.MEDIANCUT,
                                                dither=PILImage.Dither.NONE)
    buffer = io.BytesIO()
    palette.save(buffer, format="PNG", optimize=True)
    return Image(data=buffer.getvalue(), format="png")
