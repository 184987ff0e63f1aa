"""Options shared by several subcommands."""

from __future__ import annotations

import argparse

from ..errors import KauthpyError


def add_models(p: argparse.ArgumentParser) -> None:
    """--models DIR (repeatable): extra directories searched first for robots, obstacles and controls."""
    p.add_argument("--models", action="append", default=[], metavar="DIR",
                   help="a models directory searched before the problem's own (repeatable)")


def add_json(p: argparse.ArgumentParser) -> None:
    """--json: print the result as JSON."""
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def parse_params(items: list[str]) -> dict[str, str]:
    """Parse repeated --param "Key=value" options (keys may contain spaces)."""
    out = {}
    for item in items:
        if "=" not in item:
            raise KauthpyError(f"--param expects KEY=VALUE (e.g. \"Range=0.1\"), found {item!r}")
        key, value = item.rsplit("=", 1)
        out[key.strip()] = value.strip()
    return out


def parse_vector(text: str, what: str) -> list[float]:
    """Parse a whitespace- or comma-separated vector of numbers."""
    parts = text.replace(",", " ").split()
    try:
        return [float(t) for t in parts]
    except ValueError:
        bad = next(t for t in parts if not _is_float(t))
        raise KauthpyError(f"{what}: expected numbers, found {bad!r}") from None


def _is_float(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False
