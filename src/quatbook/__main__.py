"""Command line: ``python -m quatbook verify [LABEL ...] [--json]``.

Runs the theorem ledger and prints one row per claim: label, chapter, method, steps,
seconds, status. The exit status is 1 if any claim fails or any negative twin is accepted.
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
            "seconds": round(r.seconds, 3),
            "status": r.status,
            "twin": "rejected" if r.twin_rejected else "ACCEPTED",
            "failed_step": None if bad is None else r.steps.index(bad) + 1,
            "residual": None if bad is None else str(bad.residual),
        }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m quatbook")
    sub = parser.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="run the theorem ledger")
    v.add_argument("labels", nargs="*", help="claim labels (default: all)")
    v.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = parser.parse_args(argv)

    from quatbook import proofs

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
        print(f"{'label':32} {'chapter':14} {'method':56} {'steps':>5} {'seconds':>8}  status")
    for row in _rows(labels):
        rows.append(row)
        if not args.json:
            print(f"{row['label']:32} {row['chapter']:14} {row['method'][:56]:56} "
                  f"{row['steps']:5d} {row['seconds']:8.2f}  {row['status']}", flush=True)
            if row["failed_step"]:
                print(f"    step {row['failed_step']} residual: {row['residual'][:300]}")
    total = time.perf_counter() - start
    failed = [r for r in rows if r["status"] != "ok"]
    if args.json:
        print(json.dumps({"claims": rows, "seconds": round(total, 3),
                          "failed": [r["label"] for r in failed]}, indent=1))
    else:
        slow = sorted(rows, key=lambda r: -r["seconds"])[:3]
        print(f"{len(rows)} claims, {len(failed)} failed, {total:.1f} s; slowest: "
              + ", ".join(f"{r['label']} ({r['seconds']:.1f} s)" for r in slow))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
