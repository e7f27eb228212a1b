#!/usr/bin/env python3
"""The lab registry, labs.toml, for Python (./lab, the grader, the exports).

  registry.py numbers            the lab numbers, one per line
  registry.py dir N              lab N's folder name (NN_topic)
  registry.py closure N [N...]   the labs N uses, directly or not, and N itself

A bad file is one line naming labs.toml and what is wrong, exit 1.
"""
from __future__ import annotations

import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
FILE = REPO / "labs.toml"


class RegistryError(Exception):
    pass


@dataclass(frozen=True)
class Part:
    name: str
    files: tuple


@dataclass(frozen=True)
class LabEntry:
    number: int
    topic: str
    uses: tuple
    title: str = ""
    parts: tuple = field(default=())
    split: bool = False

    @property
    def nn(self) -> str:
        return f"{self.number:02d}"

    @property
    def dir(self) -> str:
        return f"{self.nn}_{self.topic}"


def load(path: Path = FILE) -> list[LabEntry]:
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise RegistryError(f"{path}: {e.strerror}")
    except tomllib.TOMLDecodeError as e:
        raise RegistryError(f"{path}: {e}")
    labs: list[LabEntry] = []
    for i, t in enumerate(data.get("lab", []), start=1):
        where = f"{path}: [[lab]] number {i}"
        num, topic = t.get("number"), t.get("topic")
        if not isinstance(num, int) or not 1 <= num <= 99:
            raise RegistryError(f"{where}: 'number' must be an integer in 1..99")
        if not isinstance(topic, str) or not topic or not all(c.islower() or c.isdigit() or c == "_" for c in topic):
            raise RegistryError(f"{where}: 'topic' must be a lower-case name")
        uses = t.get("uses", [])
        known = {l.number for l in labs}
        if not isinstance(uses, list) or any(not isinstance(u, int) or u not in known for u in uses):
            raise RegistryError(f"{where} (lab {num}): 'uses' must list lower labs listed before it")
        if num in known:
            raise RegistryError(f"{where}: lab {num} is listed twice")
        parts = []
        for p in t.get("parts", []):
            if not isinstance(p, dict) or not isinstance(p.get("name"), str) or \
                    not isinstance(p.get("files"), list) or not all(isinstance(x, str) for x in p["files"]):
                raise RegistryError(f"{where} (lab {num}): each part needs a name and a list of files")
            parts.append(Part(p["name"], tuple(p["files"])))
        split = t.get("split", False)
        if not isinstance(split, bool):
            raise RegistryError(f"{where} (lab {num}): 'split' must be true or false")
        labs.append(LabEntry(num, topic, tuple(uses), str(t.get("title", "")), tuple(parts), split))
    if not labs:
        raise RegistryError(f"{path}: no [[lab]] tables")
    return labs


def closure(labs: list[LabEntry], nums) -> list[int]:
    """The labs `nums` use, directly or through others, with `nums` themselves, sorted."""
    by = {l.number: l for l in labs}
    out, todo = set(), list(nums)
    while todo:
        n = todo.pop()
        if n in out:
            continue
        if n not in by:
            raise RegistryError(f"{FILE}: there is no lab {n}")
        out.add(n)
        todo.extend(by[n].uses)
    return sorted(out)


def main(argv: list[str]) -> int:
    try:
        labs = load()
        if argv == ["numbers"]:
            print("\n".join(str(l.number) for l in labs))
        elif len(argv) == 2 and argv[0] == "dir":
            print(next(l.dir for l in labs if l.number == int(argv[1])))
        elif len(argv) >= 2 and argv[0] == "closure":
            print(" ".join(map(str, closure(labs, [int(a) for a in argv[1:]]))))
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except RegistryError as e:
        print(f"registry: {e}", file=sys.stderr)
        return 1
    except (ValueError, StopIteration):
        print(f"registry: {' '.join(argv)}: not a lab of {FILE}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
