"""The cache of checked claims (``QUATBOOK_LEDGER_CACHE``): a claim is checked once per source, and a cached
check never answers for a claim built otherwise, nor for the command line's ``verify``."""

from __future__ import annotations

import dataclasses
import os
import pickle
import subprocess
import sys

import pytest

from quatbook.proofs import _core

LABEL = "prop-noncommutative"


@pytest.fixture()
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(_core.CACHE_VARIABLE, str(tmp_path))
    _core.run.cache_clear()
    yield tmp_path
    _core.run.cache_clear()


def _entries(folder):
    return sorted(folder.rglob("*.pickle"))


def test_a_checked_claim_is_kept_and_read_back(cache, monkeypatch):
    first = _core.run(LABEL)
    (entry,) = _entries(cache)
    assert first.ok and entry.name.startswith(LABEL + "-") and entry.parent.name == _core.source_digest()
    _core.run.cache_clear()
    monkeypatch.setattr(_core, "_check", lambda c: pytest.fail("checked again although it was cached"))
    again = _core.run(LABEL)
    assert again.ok and [s.status for s in again.steps] == [s.status for s in first.steps]


def test_a_claim_built_otherwise_is_checked_not_read_from_the_cache(cache, monkeypatch):
    _core.run(LABEL)
    claim = _core.build(LABEL)
    wrong = dataclasses.replace(claim, steps=claim.twin.steps)  # its own wrong twin as its proof
    monkeypatch.setattr(_core, "build", lambda label: wrong)
    _core.run.cache_clear()
    assert not _core.run(LABEL).verified
    assert len(_entries(cache)) == 2  # one entry per built claim


def test_an_unreadable_entry_is_checked_again(cache):
    _core.run(LABEL)
    (entry,) = _entries(cache)
    entry.write_bytes(b"not a pickle")
    _core.run.cache_clear()
    assert _core.run(LABEL).ok
    assert isinstance(pickle.loads(entry.read_bytes()), _core.ClaimResult)


def test_verify_on_the_command_line_never_reads_the_cache(cache):
    good = _core.run(LABEL)
    (entry,) = _entries(cache)
    forged = dataclasses.replace(good, structure=["forged: this entry says the claim fails"])
    entry.write_bytes(pickle.dumps(forged))
    _core.run.cache_clear()
    assert not _core.run(LABEL).ok  # what the cache says, in a process that reads it ...
    run = subprocess.run([sys.executable, "-m", "quatbook", "verify", LABEL], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0 and "forged" not in run.stdout + run.stderr, run.stdout + run.stderr  # ... not verify


LOCAL = "prop-inverse"  # its env holds local functions (quaternion_fn's), which do not pickle


def test_a_claim_holding_local_functions_is_kept_and_read_back(cache, monkeypatch):
    first = _core.run(LOCAL)
    (entry,) = _entries(cache)
    assert first.ok and entry.name.startswith(LOCAL + "-")
    _core.run.cache_clear()
    monkeypatch.setattr(_core, "_check", lambda c: pytest.fail("checked again although it was cached"))
    again = _core.run(LOCAL)
    assert again.ok and again.claim is _core.build(LOCAL)
    assert [r.step for r in again.steps] == list(again.claim.steps)  # the steps given back, in order


def test_a_changed_local_function_gives_another_key():
    from quatbook.proofs.notation import Fn

    claim = _core.build(LOCAL)
    name, fn = next((k, v) for k, v in claim.env.items() if isinstance(v, Fn))
    changed = dataclasses.replace(fn, f=lambda *args: 2 * fn.f(*args))
    assert _core._fingerprint(dataclasses.replace(claim, env={**claim.env, name: changed})) != _core._fingerprint(claim)
    assert _core._fingerprint(dataclasses.replace(claim)) == _core._fingerprint(claim)  # a copy: the same key


def test_the_key_is_the_same_in_another_process():
    code = ("import hashlib; from quatbook.proofs import _core; import quatbook.proofs as P; "
            "print(' '.join(hashlib.sha256(_core._fingerprint(_core.build(l)).encode()).hexdigest() "
            "for l in P.labels()))")
    keys = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout for seed in ("1", "2")]
    assert keys[0] and keys[0] == keys[1]


def test_an_object_without_a_deterministic_form_is_not_cached(cache, monkeypatch):
    claim = _core.build(LABEL)
    odd = dataclasses.replace(claim, env={**(claim.env or {}), "odd": object()})
    monkeypatch.setattr(_core, "build", lambda label: odd)
    _core.run.cache_clear()
    assert _core.run(LABEL).ok and _entries(cache) == []
