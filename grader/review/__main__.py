"""python3 grader/review DIR [--out OUT] [--labs N ...] [--threshold F]: the batch review
(review.html, review.json) of the submissions in DIR without grading them (grade.py
--batch writes the same beside its results)."""
from __future__ import annotations

import argparse
import os
import sys

GRADER = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, GRADER)
import build as B  # noqa: E402
import review  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="review", description=__doc__)
    ap.add_argument("batch", help="folder of submissions (one folder or archive each)")
    ap.add_argument("--out", default=None, help="where review.html/json go (default: out/grade/batch)")
    ap.add_argument("--labs", nargs="*", type=int, default=None)
    ap.add_argument("--threshold", type=float, default=review.SIM.THRESHOLD)
    a = ap.parse_args(argv)
    repo = os.path.dirname(GRADER)
    labs = [l for l in B.reference_labs(repo) if not a.labs or l.num in a.labs]
    subs = {}
    for name in sorted(e for e in os.listdir(a.batch) if not e.startswith(".")):
        student = review.student_name(name)
        subs[student], _ = B.read_submission(os.path.join(a.batch, name), labs)
    out = a.out or os.path.join(repo, "out", "grade", "batch")
    review.write_reports(out, subs, labs, repo, log=lambda m: sys.stderr.write(m + "\n"), threshold=a.threshold)
    return 0


if __name__ == "__main__":
    sys.exit(main())
