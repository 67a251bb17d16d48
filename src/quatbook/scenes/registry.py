"""The registry of the book's scenes: name -> builder, alt text, chapter, key."""

from __future__ import annotations

from . import Scene, _register
from ._text import N_
from . import rodrigues

_register(Scene(
    name="rodrigues",
    builder=rodrigues.build_rodrigues,
    alt=(N_("A vector r rotated by 110 degrees about a vertical unit axis n: r splits into r1 "
         "along the axis and r2 perpendicular to it; n cross r is perpendicular to both; the tip "
         "of r sweeps a circular arc about the axis, ending at the rotated vector r prime.")),
    chapter="rotation",
    legend=rodrigues.LEGEND,
))

_register(Scene(
    name="rodrigues-explore",
    builder=rodrigues.explorable_rodrigues,
    alt=(N_("Right: an axis n tilted 30 degrees from the vertical, a vector r and its image r prime "
         "after a turn by 120 degrees, "
         "with the translucent plane of the turn through the tip of r and the purple arc its tip "
         "sweeps. Left: S3 in stereographic view from minus 1: the image of 1 at the centre, q on "
         "the blue line along n, inside the unit sphere of the turns by 180 degrees. A plot shows q "
         "on the great circle through 1 and n, 60 degrees (theta/2) from 1. Controls change the "
         "axis and the angle.")),
    chapter="rotation",
    legend=rodrigues.LEGEND_EXPLORE,
    kind="explorable",
))

from . import gimbal  # noqa: E402

_register(Scene(
    name="gimbal-general",
    builder=gimbal.build_gimbal_general,
    alt=(N_("A gimbal of three nested rings in a general pose: the orange outer ring turns by alpha "
         "about the vertical z axis, the green middle ring by beta about its y axis, the purple "
         "inner ring by gamma about its x axis, each ring's axis drawn in its colour; the three rings "
         "lie in three different planes and an aeroplane sits in the inner ring.")),
    chapter="euler",
    legend=gimbal.LEGEND,
))
_register(Scene(
    name="gimbal-lock",
    builder=gimbal.build_gimbal_lock,
    alt=(N_("The same gimbal in gimbal lock, with beta equal to 90 degrees: the green middle ring has "
         "turned into the plane of the orange outer ring, so two of the three rings are coplanar "
         "and the inner ring's axis lies along the outer ring's vertical axis.")),
    chapter="euler",
    legend=gimbal.LEGEND,
))
_register(Scene(
    name="gimbal-lost-freedom",
    builder=gimbal.build_gimbal_lost_freedom,
    alt=(N_("The locked gimbal with a faded copy of the aeroplane after changing alpha by 120 degrees; "
         "the path of a wing tip when alpha changes (orange tube) and when gamma changes (purple "
         "dots) is the same arc about the vertical axis: at the lock the two angles do the same thing "
         "and one direction of turning is lost.")),
    chapter="euler",
    legend=gimbal.LEGEND_FREEDOM,
))

_register(Scene(
    name="gimbal-explore",
    builder=gimbal.explorable_gimbal,
    alt=(N_("A gimbal with alpha = 30, beta = 30 and gamma = 45 degrees: the orange outer ring and its "
         "vertical axis, the green middle ring and its axis, the purple inner ring and its axis, "
         "and an aeroplane in the inner ring; the three axes point three different ways. "
         "Controls for alpha, beta and gamma change the pose; at beta = 90 degrees the purple "
         "inner axis lies along the orange outer axis.")),
    chapter="euler",
    legend=gimbal.LEGEND,
    kind="explorable",
))

from . import double_cover  # noqa: E402

_register(Scene(
    name="double-cover-antipodal",
    builder=double_cover.build_double_cover_antipodal,
    alt=(N_("Two copies of an aeroplane side by side, both ending in the same pose: on the left it is "
         "turned by q, 100 degrees about the axis n (short blue arc of its nose); on the right by "
         "minus q, 260 degrees about the opposite axis minus n (long vermillion arc). Faded grey "
         "copies show the common starting pose.")),
    chapter="double_cover",
    legend=double_cover.LEGEND_ANTIPODAL,
))
_register(Scene(
    name="double-cover-full-turn",
    builder=double_cover.build_double_cover_full_turn,
    alt=(N_("A circle of unit quaternions through 1 and minus 1 (the plane of 1 and the axis n); "
         "along its upper half, from 1 on the right to minus 1 on the left, nine aeroplanes show "
         "the body turned by q(s) for s from 0 to 2 pi: the body makes one full turn and ends in "
         "its starting pose although the quaternion has gone from 1 to minus 1.")),
    chapter="double_cover",
    legend=double_cover.LEGEND_FULL_TURN,
))
_register(Scene(
    name="belt-trick",
    builder=double_cover.build_belt_trick,
    alt=(N_("Two rows of two-coloured belts, each from a grey wall on the left to a grey plate, at "
         "four stages of the belt trick: top a belt twisted once (360 degrees), below one twisted "
         "twice (720 degrees). In the middle stages both belts bend through space as their plates "
         "are carried, without turning, down and round a black loop; at the end the 720 degree belt "
         "lies flat and the 360 degree belt still has a full twist, now the other way.")),
    chapter="double_cover",
    legend=double_cover.LEGEND_BELT,
))
_register(Scene(
    name="double-cover-explore",
    builder=double_cover.explorable_double_cover,
    alt=(N_("Explorable double cover: on the left an aeroplane turned by s = 150 degrees about the "
         "vertical axis n from a faded start pose, the trail of its nose behind it; on the right "
         "the quaternion path q(s) on a great circle of S3, from q (black dot) towards minus q, "
         "with the current point in vermillion; beside them the four components of q(s) plotted "
         "against s from 0 to 720 degrees, each returning to its start value only at 720.")),
    chapter="double_cover",
    legend=((N_("first full turn, s from 0 to 360°"), "#0072B2"),
            (N_("second full turn, s from 360° to 720°"), "#56B4E9"),
            (N_("the current quaternion q(s)"), "#D55E00")),
    kind="explorable",
))

from . import ball_model  # noqa: E402

_register(Scene(
    name="ball-model",
    builder=ball_model.build_ball_model,
    alt=(N_("Eight translucent balls of radius pi, two rows of four stages: each shows the belt of the "
         "belt trick at that stage as a vermillion loop of rotations starting and ending at the "
         "centre (the identity). Top, the 360 degree belt: its loop always leaves the ball at one "
         "boundary point and comes back in at the opposite one (one crossing, marked by black dots), "
         "at every stage. Below, the 720 degree belt: its loop crosses twice, the two crossings move "
         "together and cancel, and the loop shrinks to the centre.")),
    chapter="double_cover",
    legend=ball_model.LEGEND,
))

_register(Scene(
    name="belt-trick-explore",
    builder=ball_model.explorable_belt_trick,
    alt=(N_("Explorable belt trick at stage lambda = 0: two belts from a grey wall to a grey plate, "
         "left twisted once (360 degrees), right twisted twice (720 degrees); below each, its loop "
         "of rotations in a translucent ball of radius pi, running along a diameter and crossing "
         "the boundary once (left) and twice (right). Stepping lambda to 1 carries both plates "
         "round the same loop without turning them: the 720 degree belt ends flat, its loop shrunk "
         "to the centre; the 360 degree belt ends twisted the other way, its loop still crossing once.")),
    chapter="double_cover",
    legend=ball_model.LEGEND,
    kind="explorable",
))

from . import hopf  # noqa: E402

_register(Scene(
    name="hopf-fibration",
    builder=hopf.build_hopf_fibration,
    alt=(N_("Hopf fibres in stereographic projection: 24 circles, each in its own colour, lie on "
         "three nested translucent grey tori, every two of them linked; a light grey unit circle "
         "runs inside the innermost torus and a dark grey straight line (the fibre through minus 1) "
         "along their common axis. Beside them, the base sphere S2 is painted with the same "
         "continuous colours (hue around the axis through plus and minus e_x, lighter towards "
         "minus e_x), and black dots mark the base points of the drawn fibres.")),
    chapter="double_cover",
    legend=hopf.LEGEND,
))
_register(Scene(
    name="hopf-build-up",
    builder=hopf.build_hopf_build_up,
    alt=(N_("Four panels building up the Hopf fibration, each with a small base sphere painted in "
         "continuous colours and its base points marked: 1, one fibre, a circle; 2, the fibres over "
         "two opposite points of the equator, two circles linked once; 3, the fibres over eight "
         "points of the equator, lying on one translucent torus; 4, fibres over three circles of "
         "latitude on three nested translucent tori.")),
    chapter="double_cover",
    legend=hopf.LEGEND,
))
_register(Scene(
    name="hopf-explore",
    builder=hopf.explorable_hopf,
    alt=(N_("Explorable Hopf fibration: the nested translucent tori of fibres of the build-up's last "
         "stage, each fibre in the colour of its base point, and a thicker fibre over the chosen "
         "point b, at polar angle 60 degrees from minus e_x and azimuth 90 degrees, a circle "
         "linked with all the others; beside them the base sphere S2 painted with the same colours "
         "and a black dot at b.")),
    chapter="double_cover",
    legend=hopf.LEGEND,
    kind="explorable",
))


from . import interpolation  # noqa: E402

_register(Scene(
    name="slerp-vs-nlerp",
    builder=interpolation.build_slerp_vs_nlerp,
    alt=(N_("Left: the unit sphere with the path of an aeroplane's nose between two poses 160 degrees "
         "apart; blue SLERP dots at equal steps of t are evenly spaced along the path, orange "
         "NLERP rings on the same path bunch towards the ends and spread out in the middle. "
         "Right: the same interpolation in the plane of q0 and q1 in S3: evenly spaced blue SLERP "
         "dots on the arc, and orange NLERP rings on the same arc, the radial projections of equally "
         "spaced points on the grey LERP chord.")),
    chapter="interpolation",
    legend=interpolation.LEGEND_SLERP_NLERP,
))
_register(Scene(
    name="short-long-arc",
    builder=interpolation.build_short_long_arc,
    alt=(N_("Left: on the unit sphere, the nose of an aeroplane goes from the start pose to the end "
         "pose along a short blue path (SLERP from q0 to q1) or a long vermillion path (SLERP "
         "from q0 to minus q1, the same end pose). Right: in the plane of q0 and q1 in S3 the "
         "short arc joins q0 to q1, the long arc joins q0 to the antipodal point minus q1.")),
    chapter="interpolation",
    legend=interpolation.LEGEND_SHORT_LONG,
))
from . import sequence_poses  # noqa: E402

_register(Scene(
    name="sequence-interpolation",
    builder=sequence_poses.build_sequence_poses,
    alt=(N_("Five key poses of an aeroplane around a unit sphere, seen from above, and the paths of "
         "its nose direction through them: the orange piecewise SLERP path is made of great-circle "
         "arcs that meet at corners at the keys; the blue squad spline passes through the same keys "
         "without corners, making tight rounded turns at the lower keys. Small faded aeroplanes along "
         "the spline show the whole pose, roll included, at equal steps of t.")),
    chapter="interpolation",
    legend=sequence_poses.LEGEND,
))

_register(Scene(
    name="slerp-nlerp-explore",
    builder=interpolation.explorable_interpolation,
    alt=(N_("Left: the unit sphere with the path of an aeroplane's nose between two poses 160 degrees "
         "apart, eleven blue SLERP dots and eleven orange NLERP rings at equal steps of t, both on "
         "the path; the rings bunch towards the ends. The aeroplane is at SLERP(t) for t = 0.25, a "
         "faded orange twin at NLERP(t) lags behind. Right: the angle turned from q0 against t, a "
         "straight blue line for SLERP and an orange S-shaped curve for NLERP. Controls change t "
         "and the angle between the keys.")),
    chapter="interpolation",
    legend=interpolation.LEGEND_EXPLORE,
    kind="explorable",
))

from . import animation  # noqa: E402

_register(Scene(
    name="animation-slerp-vs-euler",
    builder=animation.explorable_animation,
    alt=(N_("Two aeroplanes side by side at time t = 0.5 of two motions from the same start pose to the "
         "same faded target pose: on the left by SLERP, one steady turn whose nose trail is a single "
         "smooth arc; on the right by interpolating the lecture's Euler angles linearly, a detour "
         "whose nose trail wanders. Beside them the angle from the start pose against t: a straight "
         "line for SLERP, a curve for the Euler angles.")),
    chapter="interpolation",
    legend=animation.LEGEND,
    kind="explorable",
))
