"""Atomic file output: a temp file in the target directory, fsync, then an atomic rename.

Either the complete new content is at `path`, or `path` is untouched and no temp file is left.
Without `force` an existing file is never replaced; the check is atomic where the filesystem
supports hard links (the temp file is linked to `path`, which fails if `path` exists).  With `force`
a symbolic link is written through (the file it names is replaced, the link kept), and a device, a
pipe or a socket is never replaced.
"""

from __future__ import annotations

import errno
import hashlib
import os
import re
import stat
import tempfile
import time
from pathlib import Path

from .errors import KauthpyError, OverwriteError, WriteError  # noqa: F401 (re-exported)


def cache_root() -> Path:
    """kauthpy's cache folder: $KAUTHPY_CACHE, else $XDG_CACHE_HOME/kauthpy (only an absolute value
    counts, as the XDG rule says), else ~/.cache/kauthpy. Not created here."""
    root = os.environ.get("KAUTHPY_CACHE")
    if root:
        return Path(root)
    xdg = os.environ.get("XDG_CACHE_HOME", "")
    return (Path(xdg) if os.path.isabs(xdg) else Path.home() / ".cache") / "kauthpy"


def pin_cache_root() -> None:
    """Make a relative $KAUTHPY_CACHE absolute from the working folder now (a command's start), for
    this process and its children: a plugin that changes folder then does not move the cache."""
    root = os.environ.get("KAUTHPY_CACHE")
    if root and not os.path.isabs(root):
        try:
            os.environ["KAUTHPY_CACHE"] = os.path.abspath(root)
        except OSError:         # the working folder is gone: left relative, as the user gave it
            pass


MISSING = "missing"
_UNUSABLE = {errno.ELOOP: "a symbolic link loop", errno.ENAMETOOLONG: "a name too long for the file system",
             errno.EACCES: "behind a folder that cannot be read"}


def path_kind(path: str | Path) -> str | None:
    """None for an existing regular file, else what the path is: MISSING, 'a directory', 'a device',
    'a symbolic link loop', 'a name too long for the file system', ... (never raises)."""
    try:
        mode = os.stat(path).st_mode
    except ValueError:                       # a NUL byte, which no file name can hold
        return "a name with a NUL character"
    except OSError as exc:
        return _UNUSABLE.get(exc.errno, MISSING)
    if stat.S_ISREG(mode):
        return None
    return ("a directory" if stat.S_ISDIR(mode) else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode)
            else "a pipe" if stat.S_ISFIFO(mode) else "a socket" if stat.S_ISSOCK(mode) else "not a regular file")


def regular(path: str | Path) -> bool:
    """Whether `path` is an existing regular file (False, never an exception, for any other name)."""
    return path_kind(path) is None


def content_digest(path: str | Path) -> str:
    """SHA-1 of a file's bytes (OSError if it cannot be read): what caches key a file's content on."""
    h = hashlib.sha1()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def not_regular(path: str | Path) -> str | None:
    """What a path that is not a regular file is ('a directory', 'a device', ...), else None (also when missing)."""
    kind = path_kind(path)
    return None if kind == MISSING else kind


def _umask() -> int:
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return 0o022


def _refuse(path: Path) -> OverwriteError:
    return OverwriteError("file exists; pass --force to overwrite it", file=str(path))


def _fsync_dir(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


ORPHAN_AGE = 60.0        # seconds: a temporary file of a dead process this old is left from a kill
NAME_MAX = 255           # bytes in one path component (Linux)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:                          # EPERM: another user's live process
        return True
    return True


def remove_orphans(folder: Path, prefix: str, tail: str) -> None:
    """Delete the temporary files `<prefix><pid><tail>` (tail a regular expression) in `folder` that a
    killed process left: its pid is gone and the file is older than ORPHAN_AGE.  So a SIGKILL mid-write
    leaves one only until the next write there."""
    pattern = re.compile(re.escape(prefix) + r"(\d+)" + tail)
    try:
        found = [(n, int(m.group(1))) for n in os.listdir(folder) if (m := pattern.fullmatch(n))]
    except OSError:
        return
    now = time.time()
    for name, pid in found:
        if pid == os.getpid() or _alive(pid):
            continue
        try:
            if now - os.lstat(folder / name).st_mtime > ORPHAN_AGE:
                os.unlink(folder / name)
        except OSError:
            pass


def _publish(tmp: str, path: Path, force: bool) -> None:
    """Move the finished temp file to `path` (never replacing an existing file unless `force`)."""
    if force:
        os.replace(tmp, path)
        return
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise _refuse(path) from None
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EXDEV, errno.EMLINK,
                             errno.ENOSYS, errno.EACCES):
            raise
        if os.path.lexists(path):          # no hard links here: check, then rename
            raise _refuse(path) from None
        os.replace(tmp, path)
        return
    try:
        os.unlink(tmp)
    except OSError:
        pass


def atomic_write_bytes(path: str | Path, data: bytes, *, force: bool = False) -> Path:
    """Write `data` to `path` atomically; refuse to replace an existing file unless `force`."""
    path = Path(path)
    if path.is_dir():
        raise WriteError("is a directory, not a file", file=str(path))
    if not force and os.path.lexists(path):
        raise _refuse(path)
    if path.is_symlink():                     # write the file the link names, and keep the link
        path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():  # a device, a FIFO, a socket: never replaced
        raise WriteError("is not a regular file (a device, a pipe or a socket); not replaced", file=str(path))
    directory = path.parent if str(path.parent) else Path(".")
    if not directory.is_dir():
        raise WriteError(f"directory '{directory}' does not exist", file=str(path))
    existing_mode = None
    if force and path.is_file():
        existing_mode = path.stat().st_mode & 0o7777
    tmp = None
    try:
        remove_orphans(directory, f".{path.name}.", r"\.[A-Za-z0-9_]{8}\.tmp")    # mkstemp's 8 characters
        prefix = f".{path.name}.{os.getpid()}."
        if len(os.fsencode(prefix)) + 12 > NAME_MAX:     # a name near the limit: no room for the pid
            prefix = f".{path.name}."
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=prefix, suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, existing_mode if existing_mode is not None else 0o666 & ~_umask())
        _publish(tmp, path, force)
        tmp = None
    except KauthpyError:
        raise
    except OSError as exc:
        raise WriteError(f"cannot write: {exc.strerror or exc}", file=str(path)) from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
    _fsync_dir(directory)
    return path


def atomic_write_text(path: str | Path, text: str, *, force: bool = False,
                      encoding: str = "utf-8") -> Path:
    """Write `text` to `path` atomically (no newline translation); see atomic_write_bytes."""
    try:
        data = text.encode(encoding)
    except UnicodeEncodeError as exc:
        raise WriteError(f"text cannot be encoded as {encoding}: {exc.reason}", file=str(path)) from None
    return atomic_write_bytes(path, data, force=force)


__all__ = ["OverwriteError", "WriteError", "atomic_write_bytes", "atomic_write_text", "remove_orphans"]
