"""Lark LALR parsers built once per grammar and kept in the user's cache directory."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import lark

from ..fileio import cache_root, regular


def cache_dir() -> Path | None:
    """kauthpy's private cache folder (created on demand), or None when it cannot be made."""
    path = cache_root()
    try:
        path.mkdir(mode=0o700, parents=True, exist_ok=True)
    except OSError:
        return None
    return path if os.access(path, os.W_OK) else None


def lalr_parser(grammar: str, **options) -> lark.Lark:
    """A Lark LALR parser for `grammar`, loaded from the cache when this grammar was built before."""
    options.setdefault("parser", "lalr")
    folder = cache_dir()
    if folder is None:
        return lark.Lark(grammar, **options)
    key = hashlib.sha256(repr((grammar, sorted(options.items()), lark.__version__)).encode()).hexdigest()[:24]
    # a private folder (0700), not the shared temporary directory: lark's cache is a pickle
    entry = folder / f"lark-{key}.cache"
    if os.path.lexists(entry) and not regular(entry):   # a FIFO there would block the read forever
        return lark.Lark(grammar, **options)
    try:
        return lark.Lark(grammar, cache=str(entry), **options)
    except (OSError, EOFError, ValueError):
        return lark.Lark(grammar, **options)
