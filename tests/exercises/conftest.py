"""Shared answers for the checker tests: malformed inputs every checker must survive."""

import numpy as np
import pytest


def _raises(*args):
    raise RuntimeError("student bug")


#: Answers that are not answers at all; every checker must return a Feedback, not raise.
MALFORMED = {
    "none": None,
    "string": "abc",
    "nan": np.nan,
    "nan-array": np.full(4, np.nan),
    "inf-list": [np.inf, 0, 0, 0],
    "wrong-shape": np.zeros((2, 5)),
    "ragged": [[1, 2], [3]],
    "dict": {"w": 1},
    "bool": True,
    "complex": [1j, 0, 0, 0],
    "function-that-raises": _raises,
    "object": object(),
}


@pytest.fixture(params=sorted(MALFORMED), ids=sorted(MALFORMED))
def malformed(request):
    return MALFORMED[request.param]
