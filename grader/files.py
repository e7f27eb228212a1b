"""Writing the grader's outputs (stdlib only)."""
from __future__ import annotations

import os
import tempfile


def atomic_write(path: str, text: str) -> None:
    """Writes `text` to `path` through a temporary file in the same folder and a rename,
    so a reader (Gradescope, a browser, a second run) never sees a half-written file."""
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=d)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)
