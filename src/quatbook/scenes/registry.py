"""The registry of the book's scenes: name -> builder, alt text, chapter, key."""

from __future__ import annotations

from . import Scene, _register
from . import rodrigues

_register(Scene(
    name="rodrigues",
    builder=rodrigues.build_rodrigues,
    alt=("A vector r rotated by 110 degrees about a vertical unit axis n: r splits into r1 "
         "along the axis and r2 perpendicular to it; n cross r is perpendicular to both; the tip "
         "of r sweeps a circular arc about the axis, ending at the rotated vector r prime."),
    chapter="rotation",
    legend=rodrigues.LEGEND,
))
