#!/usr/bin/env python3
"""Checks the render plan and run report that `rasterlab_render --plan-json FILE` wrote.

The plan tests (labs/apps/CMakeLists.txt, rasterlab_render_check's ENTRY, NO_ENTRY,
COUNTER, DEPTH, CULL, CULL_REASON and CAMERA) check entries of the plan and counters of
the report, not the prose of --explain / --stats:

  check_plan.py FILE [--entry LIST REGEX]... [--no-entry LIST REGEX]...
                [--counter ID OP VALUE]... [--depth yes|no] [--cull back|none]
                [--cull-reason REGEX] [--camera REGEX]

  LIST      passes, buffers, attributes or left_out (the plan's lists; a left_out
            entry is matched as "what: why"), or stages (the names of the report's
            stages, e.g. "write exr")
  --entry     some entry of LIST matches REGEX (re.search)
  --no-entry  no entry of LIST matches REGEX
  --counter   the report's counter ID (its C++ id, e.g. shadow_passes) compares to
              VALUE (an integer) by OP: = (or ==), >, <, >=, <=, !=. A counter the run
              did not report fails the check (it is never taken as 0).
  --depth     the plan has a depth buffer (yes) or not (no)
  --cull      the plan's cull mode
  --cull-reason, --camera  the plan's cull reason / camera description matches REGEX

Every failed check is printed (with what the plan held instead); the exit status is 1
when one failed, 2 when FILE is missing or not such a JSON file (or the arguments are
bad), 0 otherwise. Standard library only.
"""
import argparse
import json
import re
import sys

LISTS = ("passes", "buffers", "attributes", "left_out", "stages")
OPS = {
    "=": lambda a, b: a == b,
    "==": lambda a, b: a == b,
    "!=": lambda a, b: a != b,
    ">": lambda a, b: a > b,
    "<": lambda a, b: a < b,
    ">=": lambda a, b: a >= b,
    "<=": lambda a, b: a <= b,
}


class BadFile(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise BadFile(f"cannot read it: {e.strerror}")
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise BadFile(f"not JSON: {e}")
    if not isinstance(doc, dict) or not isinstance(doc.get("plan"), dict) or not isinstance(doc.get("report"), dict):
        raise BadFile('not a --plan-json file (no "plan" and "report" objects)')
    plan, report = doc["plan"], doc["report"]

    def strings(obj, key, where):
        v = obj.get(key)
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            raise BadFile(f'{where}."{key}" is not a list of strings')
        return v

    def pairs(obj, key, a, b, where):
        v = obj.get(key)
        if not isinstance(v, list) or not all(
            isinstance(x, dict) and isinstance(x.get(a), str) and isinstance(x.get(b), (str, int, float)) for x in v
        ):
            raise BadFile(f'{where}."{key}" is not a list of {{"{a}", "{b}"}} objects')
        return v

    lists = {k: strings(plan, k, "plan") for k in ("passes", "buffers", "attributes")}
    lists["left_out"] = [f"{x['what']}: {x['why']}" for x in pairs(plan, "left_out", "what", "why", "plan")]
    lists["stages"] = [x["name"] for x in pairs(report, "stages", "name", "ms", "report")]
    counters = report.get("counters")
    if not isinstance(counters, dict) or not all(isinstance(v, int) and not isinstance(v, bool) for v in counters.values()):
        raise BadFile('report."counters" is not an object of integers')
    for key in ("depth",):
        if not isinstance(plan.get(key), bool):
            raise BadFile(f'plan."{key}" is not true or false')
    for key in ("cull", "cull_reason", "camera"):
        if not isinstance(plan.get(key), str):
            raise BadFile(f'plan."{key}" is not a string')
    return plan, lists, counters


def regex(text):
    try:
        return re.compile(text)
    except re.error as e:
        raise argparse.ArgumentTypeError(f"bad regex {text!r}: {e}")


def main(argv):
    ap = argparse.ArgumentParser(prog="check_plan.py", description=__doc__.split("\n")[0])
    ap.add_argument("file")
    ap.add_argument("--entry", nargs=2, action="append", default=[], metavar=("LIST", "REGEX"))
    ap.add_argument("--no-entry", nargs=2, action="append", default=[], metavar=("LIST", "REGEX"))
    ap.add_argument("--counter", nargs=3, action="append", default=[], metavar=("ID", "OP", "VALUE"))
    ap.add_argument("--depth", choices=("yes", "no"))
    ap.add_argument("--cull", choices=("back", "none"))
    ap.add_argument("--cull-reason", type=regex)
    ap.add_argument("--camera", type=regex)
    a = ap.parse_args(argv)

    entries, counters_wanted = [], []
    for flag, items, want in (("--entry", a.entry, True), ("--no-entry", a.no_entry, False)):
        for lst, rx in items:
            if lst not in LISTS:
                ap.error(f"{flag}: {lst!r} is not a list (known: {', '.join(LISTS)})")
            try:
                entries.append((flag, lst, rx, regex(rx), want))
            except argparse.ArgumentTypeError as e:
                ap.error(f"{flag} {lst}: {e}")
    for cid, op, value in a.counter:
        if op not in OPS:
            ap.error(f"--counter {cid}: {op!r} is not an operator (known: {' '.join(OPS)})")
        try:
            counters_wanted.append((cid, op, int(value)))
        except ValueError:
            ap.error(f"--counter {cid} {op}: {value!r} is not an integer")
    if not (entries or counters_wanted or a.depth or a.cull or a.cull_reason or a.camera):
        ap.error("no check given")

    try:
        plan, lists, counters = load(a.file)
    except BadFile as e:
        print(f"check_plan.py: {a.file}: {e}", file=sys.stderr)
        return 2

    failed = []

    def show(lst):
        return "".join(f"\n    - {x}" for x in lists[lst]) if lists[lst] else " (none)"

    for flag, lst, text, rx, want in entries:
        hits = [x for x in lists[lst] if rx.search(x)]
        if want and not hits:
            failed.append(f"{flag} {lst} {text!r}: no entry of {lst} matches; {lst}:{show(lst)}")
        elif not want and hits:
            failed.append(f"{flag} {lst} {text!r}: matched by" + "".join(f"\n    - {x}" for x in hits))
    for cid, op, value in counters_wanted:
        if cid not in counters:
            failed.append(f"--counter {cid} {op} {value}: the run reported no counter {cid} "
                          f"(reported: {', '.join(counters) or 'none'})")
        elif not OPS[op](counters[cid], value):
            failed.append(f"--counter {cid} {op} {value}: {cid} is {counters[cid]}")
    if a.depth and plan["depth"] != (a.depth == "yes"):
        failed.append(f"--depth {a.depth}: the plan has {'a' if plan['depth'] else 'no'} depth buffer")
    if a.cull and plan["cull"] != a.cull:
        failed.append(f"--cull {a.cull}: the plan culls {plan['cull']!r}")
    if a.cull_reason and not a.cull_reason.search(plan["cull_reason"]):
        failed.append(f"--cull-reason {a.cull_reason.pattern!r}: the cull reason is {plan['cull_reason']!r}")
    if a.camera and not a.camera.search(plan["camera"]):
        failed.append(f"--camera {a.camera.pattern!r}: the camera is {plan['camera']!r}")

    for f in failed:
        print(f"check_plan.py: {a.file}: FAILED {f}")
    if not failed:
        n = len(entries) + len(counters_wanted) + sum(x is not None for x in (a.depth, a.cull, a.cull_reason, a.camera))
        print(f"check_plan.py: {a.file}: {n} check(s) passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
