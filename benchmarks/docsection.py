"""Shared by the benchmark scripts: the corpus, the machine's description and docs/benchmarks.md sections."""

from __future__ import annotations

import fcntl
import os
import platform
import re
import subprocess
import sys
from pathlib import Path

from kauthpy.fileio import atomic_write_text

DOCS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"
DEMOS = Path(__file__).resolve().parents[2] / "shared" / "kautham-demos" / "demos" / "OMPL_geo_demos"


def corpus_missing(need: Path = DEMOS) -> bool:
    """True (and says so on stderr) when the Kautham corpus, or the file of it a script needs, is absent."""
    if need.exists():
        return False
    print(f"the Kautham demos are not in {DEMOS} ({need.name} missing); nothing to measure", file=sys.stderr)
    return True


def machine() -> str:
    """'model name, N CPUs, Python x.y.z' from lscpu (or os.cpu_count)."""
    model, cpus = platform.processor() or "unknown CPU", os.cpu_count()
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "Model name":
                model = value.strip()
            elif key.strip() == "CPU(s)":
                cpus = value.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return f"{model}, {cpus} CPUs, Python {platform.python_version()}"


def write_section(heading: str, text: str, docs: Path = DOCS) -> None:
    """Replace (or append) only the section called `heading` of docs/benchmarks.md."""
    docs.parent.mkdir(parents=True, exist_ok=True)
    # one writer at a time (several benchmark scripts may finish together), then an atomic replace
    with open(docs.with_suffix(".md.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        old = docs.read_text() if docs.exists() else "# Benchmarks\n\n"
        pat = re.compile(rf"^{re.escape(heading)}\n.*?(?=^## |\Z)", re.S | re.M)
        body = text.rstrip("\n") + "\n\n"        # a blank line before the next section's heading
        new = pat.sub(lambda m: body, old, count=1) if pat.search(old) else old.rstrip("\n") + "\n\n" + body
        new = new.rstrip("\n") + "\n"
        atomic_write_text(docs, new, force=True)


def command_line(script: str, argv: list[str] | None) -> str:
    """The command a benchmark ran as, for its section: `python benchmarks/SCRIPT ARGS`."""
    return f"python benchmarks/{script}" + "".join(f" {a}" for a in (argv if argv is not None else sys.argv[1:]))


def publish(heading: str, text: str, no_docs: bool) -> int:
    """Print a benchmark's section and, unless no_docs, write it into docs/benchmarks.md; exit code 0."""
    print(text)
    if not no_docs:
        write_section(heading, text)
    return 0
