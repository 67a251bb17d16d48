"""Formal proofs elsewhere, and what sympy does not establish, per claim label.

``FORMAL[label]`` lists proofs of the same statement (or of the statement it is part of)
in proof assistants; ``LIMITS[label]`` says, in words, what the ledger's procedures do
not establish for that claim. Both are shown with the claim (see
:mod:`quatbook.proofs._render`).

Examples
--------
>>> FORMAL["thm-rodrigues"][0].text
'coq-robot (Coq): rodriguesP'
"""

from __future__ import annotations

import collections

from quatbook.proofs._text import N_


class Formal(collections.namedtuple("Formal", "system name url")):
    """A formal proof elsewhere: the system, the theorem's name, a link."""

    __slots__ = ()

    @property
    def text(self) -> str:
        return f"{self.system}: {self.name}"


COQ_ROBOT = "https://github.com/affeldt-aist/coq-robot/blob/master/"
_QUAT_ROT = Formal("coq-robot (Coq)", "quat_rot_isRot", COQ_ROBOT + "quaternion.v")
_RODRIGUES = Formal("coq-robot (Coq)", "rodriguesP", COQ_ROBOT + "rot.v")
_SO_ROT = Formal("coq-robot (Coq)", "SO_isRot", COQ_ROBOT + "rot.v")
_AFP = Formal("Isabelle AFP", "Quaternions", "https://www.isa-afp.org/entries/Quaternions.html")
_TNLEAN = Formal("TNLean (Lean 4)", "SpinCover.spinHalfCover_surjective_onto_SO3",
                 "https://github.com/LionSR/TNLean/blob/main/TNLean/Algebra/SpinCover/EulerAngles.lean")

FORMAL: dict = {
    "thm-rodrigues": (_RODRIGUES,),
    "thm-conjugation-rotation": (_QUAT_ROT,),
    "thm-covering-onto": (_SO_ROT, _TNLEAN),
    "thm-multiplication-table": (_AFP,),
    "prop-norm-multiplicative": (_AFP,),
    "prop-inverse": (_AFP,),
}

LIMITS: dict = {
    "thm-covering-onto": (
        N_("sympy checks the identities of the construction; that every $M \\in SO(3)$ is reached "
        "(surjectivity onto $SO(3)$) also needs angles with prescribed cosine and sine, whose "
        "existence is argued in prose.")),
    "thm-slerp-uniform": (
        N_("sympy checks that the angle from $q_0$ is $t\\theta$ and the speed is the constant $\\theta$; "
        "uniformity as a statement about measure (equal arcs in equal times, for every "
        "sub-interval) follows from it but is not itself checked.")),
    "prop-nlerp-same-path": (
        N_("the existence of the angle $\\varphi(t)$ is argued in prose; that normalised LERP is not "
        "uniform is decided by comparing two speeds, not as a statement about measure.")),
    "prop-polar-form": (
        N_("the existence of $\\alpha = \\arccos s$ (and the case $\\mathbf v = \\mathbf 0$) is argued in "
        "prose; sympy checks that the polar form with these values is $q$.")),
    "prop-hopf-fiber-circle": (
        N_("the existence of the parameter $t$ of a point of the circle is argued in prose; the rest "
        "is decided.")),
    "prop-x-to-y": (
        N_("the existence of the angle $\\varphi$ is argued in prose; the rest is decided.")),
}
