"""A benchmark's results folder: its own files, and which names a log may take beside them."""

from __future__ import annotations

import posixpath

LOCK_NAME = ".kauthpy-benchmark.lock"
REPORT_NAME = "report.html"
CONSOLE_DIR = "console"
PLOT_DIR = "plots"
MAX_COMPONENT = 255         # bytes in one path component (Linux's NAME_MAX)


def log_name(text: str) -> str:
    """A log's name as a normalized relative POSIX path ('./a//b.log' -> 'a/b.log')."""
    return posixpath.normpath(text.replace("\\", "/")) if text else ""


def log_name_problem(text: str) -> str | None:
    """Why `text` cannot name a log inside a results folder, or None when it can."""
    raw = text.replace("\\", "/")
    name = log_name(text)
    if (not raw or raw.startswith("/") or raw.endswith("/") or raw.rsplit("/", 1)[-1] in ("", ".")
            or name in (".", "..") or name.startswith("../")):
        return "is not a relative file name inside the results folder"
    if any(len(part.encode("utf-8", "surrogateescape")) > MAX_COMPONENT for part in name.split("/")):
        return f"has a path component longer than {MAX_COMPONENT} bytes"
    if name.endswith((".db", ".db-wal", ".db-shm", ".db-journal")):
        return "would overwrite a benchmark database"
    if name == REPORT_NAME:
        return "would overwrite the HTML report"
    if name == LOCK_NAME:
        return "would overwrite the folder's lock"
    for folder, what in ((PLOT_DIR, "the plots folder"), (CONSOLE_DIR, "the console output folder")):
        if name == folder or name.startswith(folder + "/"):
            return f"would write into {what}"
    return None


def nested(names) -> tuple[str, str] | None:
    """Two log names of which one is a folder of the other ('a.log', 'a.log/b.log'), or None."""
    ordered = sorted(set(names))
    for a in ordered:
        for b in ordered:
            if b.startswith(a + "/"):
                return a, b
    return None
