"""The cached Lark parsers: built once, reused, and rebuilt when the cache file is damaged."""

import os

from kauthpy.formats import grammar

GRAMMAR = r"""
start: NAME+
NAME: /[a-z]+/
%ignore " "
"""


def test_parser_is_cached_in_a_private_folder_and_survives_a_damaged_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    first = grammar.lalr_parser(GRAMMAR)
    files = list((tmp_path / "kauthpy").glob("lark-*.cache"))
    assert len(files) == 1
    assert (tmp_path / "kauthpy").stat().st_mode & 0o077 == 0
    files[0].write_bytes(b"not a pickle")
    second = grammar.lalr_parser(GRAMMAR)
    assert first.parse("ab cd").children == second.parse("ab cd").children == ["ab", "cd"]


def test_unwritable_cache_falls_back_to_building(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))  # a file, so no folder can be made below it
    assert grammar.cache_dir() is None
    assert grammar.lalr_parser(GRAMMAR).parse("x").children == ["x"]


def test_the_cache_root_follows_kauthpy_cache_then_an_absolute_xdg_cache_home(monkeypatch, tmp_path):
    from pathlib import Path

    from kauthpy.fileio import cache_root

    monkeypatch.delenv("KAUTHPY_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache_root() == tmp_path / "kauthpy"
    for relative in ("", "rel/cache"):                      # the XDG rule: not absolute means unset
        monkeypatch.setenv("XDG_CACHE_HOME", relative)
        assert cache_root() == Path.home() / ".cache" / "kauthpy"
    monkeypatch.setenv("KAUTHPY_CACHE", str(tmp_path / "mine"))
    assert cache_root() == tmp_path / "mine"
    # a command pins a relative one where it started, for itself and its children, whatever folder a
    # plugin changes to later; a working folder that is gone leaves it as given
    from kauthpy.fileio import pin_cache_root

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    monkeypatch.chdir(tmp_path / "a")
    monkeypatch.setenv("KAUTHPY_CACHE", "rel")
    pin_cache_root()
    monkeypatch.chdir(tmp_path / "b")
    assert cache_root() == tmp_path / "a" / "rel" and os.environ["KAUTHPY_CACHE"] == str(tmp_path / "a" / "rel")
    (tmp_path / "gone").mkdir()
    monkeypatch.chdir(tmp_path / "gone")
    (tmp_path / "gone").rmdir()
    monkeypatch.setenv("KAUTHPY_CACHE", "rel")
    pin_cache_root()
    assert cache_root() == Path("rel")


def test_a_cache_entry_that_is_no_regular_file_is_passed_by(tmp_path, monkeypatch):
    """A FIFO where the pickle goes would block the read forever: the parser is built instead."""
    import os
    import threading

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    grammar.lalr_parser(GRAMMAR)
    (entry,) = (tmp_path / "kauthpy").glob("lark-*.cache")
    entry.unlink()
    os.mkfifo(entry)
    out = []
    t = threading.Thread(target=lambda: out.append(grammar.lalr_parser(GRAMMAR).parse("x").children), daemon=True)
    t.start()
    t.join(30)
    if t.is_alive():                                 # unblock the reader before failing
        with open(entry, "wb"):
            pass
    assert out == [["x"]]
