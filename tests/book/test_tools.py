"""The build tools' own examples (``tools/*.py``): pytest collects the package's doctests, not these scripts',
which import each other as top-level modules (they run as ``python tools/<name>.py``)."""

from __future__ import annotations

import doctest
import importlib
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[2] / "tools"


@pytest.mark.parametrize("name", ["build_book", "latexpdf", "catalogues"])
def test_the_tool_doctests(name, monkeypatch):
    monkeypatch.syspath_prepend(str(TOOLS))
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 1 and result.failed == 0, result

