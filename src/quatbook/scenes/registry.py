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

from . import gimbal  # noqa: E402

_register(Scene(
    name="gimbal-general",
    builder=gimbal.build_gimbal_general,
    alt=("A gimbal of three nested rings in a general pose: the orange outer ring turns by alpha "
         "about the vertical z axis, the green middle ring by beta about its y axis, the purple "
         "inner ring by gamma about its x axis; the three rings lie in three different planes and "
         "a small aeroplane sits in the inner ring."),
    chapter="euler",
    legend=gimbal.LEGEND,
))
_register(Scene(
    name="gimbal-lock",
    builder=gimbal.build_gimbal_lock,
    alt=("The same gimbal in gimbal lock, with beta equal to 90 degrees: the green middle ring has "
         "turned into the plane of the orange outer ring, so two of the three rings are coplanar "
         "and the inner ring's axis lies along the outer ring's vertical axis."),
    chapter="euler",
    legend=gimbal.LEGEND,
))
_register(Scene(
    name="gimbal-lost-freedom",
    builder=gimbal.build_gimbal_lost_freedom,
    alt=("The locked gimbal with a faded copy of the aeroplane after changing alpha by 120 degrees; "
         "the path of a wing tip when alpha changes (orange tube) and when gamma changes (purple "
         "dots) is the same arc about the vertical axis: at the lock the two angles do the same thing "
         "and one direction of turning is lost."),
    chapter="euler",
    legend=gimbal.LEGEND_FREEDOM,
))
