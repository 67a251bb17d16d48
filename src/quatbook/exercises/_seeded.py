"""Fresh numbers: an exercise's data drawn from a seed, and its answer computed for that seed.

A student puts their student number (or any whole number) in the "new numbers"
cell; :func:`rng` gives a generator that depends on the exercise and the seed
only, so the data printed for a seed are the data the checker uses for it. Two
students with different numbers get different, checked work; seed 0 gives the
numbers printed in the book.

Examples
--------
>>> a = rng("ex-demo", 12345).integers(0, 100, 3)
>>> b = rng("ex-demo", 12345).integers(0, 100, 3)
>>> bool((a == b).all())
True
>>> as_seed("12")
Traceback (most recent call last):
...
quatbook.exercises._feedback.Malformed: Expected the seed to be a whole number such as your student number 123456, got the string '12'.
"""

from __future__ import annotations

import zlib

import numpy as np

from ..i18n import translator
from ._feedback import Malformed
from ._plain import describe, in_words

_ = translator("exercises")

__all__ = ["as_seed", "rng", "MAX_SEED"]

#: Seeds run from 0 to this number.
MAX_SEED = 10**12


def as_seed(seed):
    """The seed as an int, or raise Malformed naming what it got."""
    tree = describe(seed)
    if tree[0] == "Integer" and 0 <= int(tree[1]) <= MAX_SEED:
        return int(tree[1])
    if tree[0] == "Integer":
        raise Malformed(_("Expected the seed to be a whole number from 0 to {max_seed}, got {got}.").format(
                            max_seed=MAX_SEED, got=tree[1]))
    if tree[0] == "String":
        raise Malformed(_("Expected the seed to be a whole number such as your student number 123456, got the string "
                          "{got!r}.").format(got=tree[1]))
    raise Malformed(_("Expected the seed to be a whole number such as your student number 123456, got {got}.").format(
                        got=in_words(tree)))


def rng(exercise, seed):
    """The generator of the exercise's data for `seed` (the same on every machine)."""
    return np.random.default_rng([zlib.crc32(exercise.encode()), as_seed(seed)])
