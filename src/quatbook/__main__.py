"""Command line: ``python -m quatbook verify [LABEL ...] [--json]``.

Runs the theorem ledger and prints one row per claim: label, chapter, method, steps,
steps argued in prose, seconds, status. The exit status is 1 if any claim fails or any
negative twin is accepted. ``--mutants`` runs the ledger's own mutation test
(:mod:`quatbook.proofs.mutants`). Without sympy it prints which extra to install.
"""

from __future__ import annotations

import argparse
import json
import sys
import time


def _rows(labels):
    from quatbook import proofs

    for label in labels:
        r = proofs.verify(label)
        bad = r.first_failure()
        yield {
            "label": label,
            "chapter": r.claim.chapter,
            "method": r.claim.method,
            "steps": len(r.steps),
            "prose": r.argued,
            "kind": r.claim.kind,
            "structure": list(r.structure) + list(getattr(r, "notation", [])),
            "seconds": round(r.seconds, 3),
            "status": r.status,
            "twin": "rejected" if r.twin_rejected else "ACCEPTED",
            "failed_step": None if bad is None else r.steps.index(bad) + 1,
            "residual": None if bad is None else str(bad.residual),
            "error": None if bad is None else bad.error,
        }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m quatbook")
    sub = parser.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="run the theorem ledger")
    v.add_argument("labels", nargs="*", help="claim labels (default: all)")
    v.add_argument("--json", action="store_true", help="print JSON instead of a table")
    v.add_argument("--mutants", action="store_true",
                   help="run the mutation test: every mutant of the ledger must be rejected")
    v.add_argument("--sample", type=int, default=0,
                   help="with --mutants: keep every K-th mutant (deterministic), 0 = all")
    args = parser.parse_args(argv)
    # verify checks every claim itself: a cache of checked claims (QUATBOOK_LEDGER_CACHE) is not consulted
    import os

    os.environ.pop("QUATBOOK_LEDGER_CACHE", None)

    try:
        import sympy  # noqa: F401
    except ImportError:
        print('The theorem ledger needs sympy: pip install "quatbook[proofs]"', file=sys.stderr)
        return 2
    from quatbook import proofs

    if args.mutants:
        from quatbook.proofs import mutants

        return mutants.main(args.labels, sample=args.sample, as_json=args.json)

    labels = args.labels or proofs.labels()
    try:
        for label in labels:
            proofs.get_claim(label)
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    start = time.perf_counter()
    rows = []
    if not args.json:
        print(f"{'label':32} {'chapter':14} {'method':56} {'steps':>5} {'prose':>5} {'seconds':>8}  status")
    for row in _rows(labels):
        rows.append(row)
        if not args.json:
            print(f"{row['label']:32} {row['chapter']:14} {row['method'][:56]:56} "
                  f"{row['steps']:5d} {row['prose']:5d} {row['seconds']:8.2f}  {row['status']}", flush=True)
            if row["failed_step"]:
                print(f"    step {row['failed_step']} residual: {row['residual'][:300]}")
            for problem in row["structure"][:5]:
                print(f"    {problem[:300]}")
    total = time.perf_counter() - start
    failed = [r for r in rows if r["status"] != "ok"]
    prose = sum(r["prose"] for r in rows)
    if args.json:
        print(json.dumps({"claims": rows, "seconds": round(total, 3), "prose_steps": prose,
                          "failed": [r["label"] for r in failed]}, indent=1))
    else:
        slow = sorted(rows, key=lambda r: -r["seconds"])[:3]
        print(f"{len(rows)} claims, {len(failed)} failed, {prose} steps argued in prose, "
              f"{total:.1f} s; slowest: "
              + ", ".join(f"{r['label']} ({r['seconds']:.1f} s)" for r in slow))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
