"""Files written under a temporary name and renamed, so a reader never sees half a file."""

from __future__ import annotations

import errno
import os
import shutil
from collections.abc import Callable
from pathlib import Path

from cocarry.errors import OutputError


def describe_os_error(path: Path, exc: OSError) -> str:
    """One line naming the file and what went wrong (a full disk says how much is free)."""
    reason = exc.strerror or str(exc)
    if exc.errno == errno.ENOSPC:
        free = free_bytes(path)
        if free is not None:
            reason += f" ({free / 1e6:.1f} MB free)"
    return f"cannot write {path}: {reason}"


def free_bytes(path: Path) -> int | None:
    """Free space [bytes] on the file system holding ``path`` (or its nearest parent)."""
    probe = Path(path).absolute()
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    try:
        return shutil.disk_usage(probe).free
    except OSError:
        return None


def replace_atomically(path: Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp)`` on a temporary name beside ``path``, flush it, rename it to ``path``.

    An earlier ``path`` stays whole until the rename; an interrupted write leaves at most a
    ``.tmp`` file beside it.

    Raises:
        OutputError: The file cannot be written (permissions, full disk, ...): one line.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        with open(tmp, "rb") as handle:
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OutputError(describe_os_error(path, exc)) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def write_text_atomically(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return replace_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def copy_atomically(source: Path, path: Path) -> Path:
    """Copy ``source`` to ``path`` atomically."""
    return replace_atomically(path, lambda tmp: shutil.copyfile(source, tmp))


def replace_folder_atomically(folder: Path, fill: Callable[[Path], object]) -> Path:
    """Call ``fill(tmp)`` on a new folder beside ``folder``, then put it in ``folder``'s place.

    What ``folder`` held before (e.g. the figures of an earlier run) is gone afterwards,
    not mixed with the new files; until the swap it stays whole.

    Raises:
        OutputError: The folder cannot be written: one line.
    """
    folder = Path(folder)
    tmp = folder.with_name(f".{folder.name}.{os.getpid()}.new")
    old = folder.with_name(f".{folder.name}.{os.getpid()}.old")
    try:
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        fill(tmp)
        if folder.exists():
            os.replace(folder, old)
        os.replace(tmp, folder)
        shutil.rmtree(old, ignore_errors=True)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if old.exists() and not folder.exists():
            os.replace(old, folder)
        raise OutputError(describe_os_error(folder, exc)) from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if old.exists() and not folder.exists():
            os.replace(old, folder)
        raise
    return folder
