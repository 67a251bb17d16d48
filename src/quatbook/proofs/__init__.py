"""The theorem ledger: every claim of the book, verified by sympy on every build.

Each claim has a label equal to its label in the book (``thm-rodrigues``, ...), a
statement, proof steps that a decision procedure checks, and a negative twin that the
same procedure must reject. The book calls :func:`show` after each prose proof.

Examples
--------
>>> from quatbook.proofs import labels, verify
>>> "thm-rodrigues" in labels()
True
>>> verify("prop-noncommutative").status
'ok'
"""

from __future__ import annotations

from quatbook.proofs._core import (
    METHODS,
    Claim,
    ClaimFailed,
    ClaimResult,
    Step,
    Twin,
    Word,
    build,
    chain,
    check_step,
    reduce_residual,
    run,
)
from quatbook.proofs._core import _BUILDERS
from quatbook.proofs import (  # noqa: F401  (registers the claims)
    euler,
    algebra,
    matrix_forms,
    rotation,
    double_cover,
    interpolation,
    conventions,
)
from quatbook.proofs._render import render_claim, render_errata, render_twin
from quatbook.proofs.errata import errata
from quatbook.proofs._text import _, tr

__all__ = [
    "METHODS", "Claim", "ClaimFailed", "ClaimResult", "Step", "Twin", "Word", "chain",
    "check_step", "reduce_residual", "labels", "chapters", "get_claim", "verify",
    "verify_all", "show", "show_twin", "errata", "show_errata",
]

CHAPTERS = ("euler", "algebra", "matrix_forms", "rotation", "double_cover", "interpolation", "conventions")


def labels(chapter=None):
    """Labels of the ledger's claims, in book order.

    Parameters
    ----------
    chapter : str, optional
        One of ``euler, algebra, matrix_forms, rotation, double_cover, interpolation``.

    Returns
    -------
    list of str

    Examples
    --------
    >>> labels("euler")
    ['prop-euler-matrix-rotation', 'thm-gimbal-lock', 'thm-euler-jacobian-rank']
    """
    if chapter is not None and chapter not in CHAPTERS:
        raise ValueError(
            f"Unknown chapter {chapter!r}; known chapters: {', '.join(CHAPTERS)}."
        )
    out = []
    for ch in CHAPTERS:
        if chapter in (None, ch):
            out += [lab for lab, (c, _) in _BUILDERS.items() if c == ch]
    return out


def chapters():
    """Mapping label -> chapter topic.

    Examples
    --------
    >>> chapters()["thm-rodrigues"]
    'rotation'
    """
    return {lab: _BUILDERS[lab][0] for lab in labels()}


def get_claim(label):
    """The :class:`Claim` with this label (built, not yet checked).

    Examples
    --------
    >>> get_claim("thm-foo")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: Unknown claim label 'thm-foo'; known labels: ...
    """
    return build(label)


def verify(label):
    """Check the claim ``label`` and its twin; returns a :class:`ClaimResult` (cached).

    Examples
    --------
    >>> r = verify("lem-triple-product")
    >>> r.verified, r.twin_rejected
    (True, True)
    """
    return run(label)


def verify_all(chapter=None):
    """Check every claim (of one chapter); list of :class:`ClaimResult`."""
    return [run(lab) for lab in labels(chapter)]


def show(label):
    """Display the verified chain of ``label``; raise :class:`ClaimFailed` if it fails.

    Raises
    ------
    ClaimFailed
        If a step does not verify (the message names the step and its residual), or if
        the negative twin is accepted (the check could not fail).

    Returns
    -------
    LedgerDisplay
        Its ``_repr_html_`` (what the website shows) is a table with one row per step:
        the step's mathematics split at each ``=``, the check mark (with "verified" for
        screen readers), the method and the reason; its ``_repr_latex_`` is one
        ``aligned`` block for other front ends.

    Examples
    --------
    >>> block = show("prop-noncommutative")
    >>> block._repr_latex_().startswith("$$")
    True
    >>> block._repr_html_().count('<th scope="row"') == len(verify("prop-noncommutative").steps)
    True
    """
    result = run(label)
    if result.notation:
        raise ClaimFailed(_("Claim {label!r}: a displayed formula is not the checked object: {problems}").format(
            label=label, problems="; ".join(result.notation)))
    if not result.verified:
        bad = result.first_failure()
        k = result.steps.index(bad) + 1
        raise ClaimFailed(_("Claim {label!r} failed at step {k} ({method}): residual {residual}").format(
            label=label, k=k, method=bad.step.method, residual=bad.residual))
    if not result.twin_rejected:
        raise ClaimFailed(_("The negative twin of {label!r} ({description}) was accepted: the check cannot "
                            "fail.").format(label=label, description=tr(result.claim.twin.description)))
    return render_claim(result)


def show_twin(label):
    """Display the negative twin of ``label`` and the residual that rejected it.

    Examples
    --------
    >>> "residual" in show_twin("prop-noncommutative")._repr_latex_()
    True
    >>> "rejected" in show_twin("prop-noncommutative")._repr_html_()
    True
    """
    result = run(label)
    if not result.twin_rejected:
        raise ClaimFailed(_("The negative twin of {label!r} ({description}) was accepted: the check cannot "
                            "fail.").format(label=label, description=tr(result.claim.twin.description)))
    return render_twin(result)


def show_errata():
    """Display :func:`errata` for the book's errata page.

    Examples
    --------
    >>> "corrected" in show_errata()._repr_latex_()
    True
    >>> show_errata()._repr_html_().count("<li ") == len(errata())
    True
    """
    return render_errata(errata())
