"""The folder of one run: checked before the simulation starts, written so nothing is lost.

A run folder holds one run. A new folder is written in place (the log streamed into it while
the run goes on); a folder that already holds a run is refused unless ``force`` is given, and
then the new run is written into a staging folder beside it and swapped in only once it is
complete, so the earlier run stays whole until the new one is: an interrupted run or save
never destroys it. Every file is written under a temporary name and renamed
(:mod:`cocarry.analysis.atomic_write`).
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path

from cocarry.analysis.atomic_write import describe_os_error, free_bytes
from cocarry.errors import OutputError

RUNS_ROOT = Path("runs")
STAGING_SUFFIX = ".new"
RETIRED_SUFFIX = ".old"


def default_run_folder(
    scenario: str, follower: str, backend: str, seed: int, root: Path = RUNS_ROOT
) -> Path:
    """``root/<scenario>-<follower>-<backend>-seed<n>``, or with ``-2``, ``-3``... if taken.

    Each run gets its own folder by default, so no run replaces another one unasked.
    """
    return unique_folder(root, f"{scenario}-{follower}-{backend}-seed{seed}")


def unique_folder(root: Path, base: str) -> Path:
    """``root/base``, or ``root/base-2``, ``-3``... if taken."""
    folder = Path(root) / base
    n = 1
    while folder.exists() or _staging(folder).exists():
        n += 1
        folder = Path(root) / f"{base}-{n}"
    return folder


def latest_run(root: Path = RUNS_ROOT) -> Path | None:
    """The run folder under ``root`` whose log was written last (None: there is none)."""
    candidates = [
        p
        for p in Path(root).glob("*")
        if p.is_dir() and not p.name.startswith(".") and _log_time(p) is not None
    ]
    if not candidates:
        return None
    return max(candidates, key=lambda p: _log_time(p) or 0.0)


def _log_time(folder: Path) -> float | None:
    times = [p.stat().st_mtime for p in (folder / "log.parquet",) if p.is_file()]
    times += [p.stat().st_mtime for p in (folder / "parts").glob("part-*.parquet")]
    return max(times) if times else None


def _staging(target: Path) -> Path:
    return target.with_name(f".{target.name}{STAGING_SUFFIX}")


def _retired(target: Path) -> Path:
    return target.with_name(f".{target.name}{RETIRED_SUFFIX}")


class RunFolder:
    """Where one run's files go, checked at construction (before any simulation).

    Args:
        target: The run's folder.
        force: Replace a run already in ``target`` (once the new one is complete).
        create_parents: Create missing parent folders (the default ``runs/``); an explicit
            ``--out`` must name a folder whose parent exists.
        required_bytes: Free space needed [bytes] (an estimate of the run's outputs).
        before_step: Called with the name of each step of :meth:`commit` before it is done
            (a test stops the process there to check that nothing is lost).

    Raises:
        OutputError: ``target`` is a file, its parent is missing, it already holds a run and
            ``force`` is not given, it cannot be written, or the disk is too full.
    """

    def __init__(
        self,
        target: Path,
        force: bool = False,
        create_parents: bool = False,
        required_bytes: int = 0,
        before_step: Callable[[str], None] | None = None,
    ) -> None:
        self.target = Path(target)
        self.before_step = before_step or (lambda step: None)
        _recover_swap(self.target)
        taken = self.check(self.target, force, create_parents)
        parent = self.target.absolute().parent
        if not parent.is_dir():
            try:
                parent.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise OutputError(describe_os_error(parent, exc)) from None
        self.staged = taken
        self.work = _staging(self.target) if taken else self.target
        created = not self.work.exists()
        try:
            if self.staged:
                shutil.rmtree(self.work, ignore_errors=True)
            self.work.mkdir(exist_ok=True)
            probe = self.work / f".probe-{os.getpid()}"
            probe.write_bytes(b"\0" * 4096)
            probe.unlink()
        except OSError as exc:
            raise OutputError(describe_os_error(self.work, exc)) from None
        free = free_bytes(self.work)
        if free is not None and free < required_bytes:
            if created:
                shutil.rmtree(self.work, ignore_errors=True)
            raise OutputError(
                f"cannot write {self.target}: {free / 1e6:.1f} MB free on its disk, the run "
                f"needs about {required_bytes / 1e6:.1f} MB"
            )

    @staticmethod
    def check(target: Path, force: bool = False, create_parents: bool = False) -> bool:
        """The checks of the constructor that create nothing; returns whether ``target``
        already holds a run.

        Raises:
            OutputError: As the constructor.
        """
        target = Path(target)
        if target.exists() and not target.is_dir():
            raise OutputError(f"{target} is an existing file, not a folder: give a folder")
        parent = target.absolute().parent
        if not parent.is_dir() and not create_parents:
            raise OutputError(f"cannot write {target}: its parent folder {parent} does not exist")
        taken = target.is_dir() and any(target.iterdir())
        if taken and not force:
            raise OutputError(
                f"{target} already holds a run: --force replaces it (the earlier run stays "
                "until the new one is saved), or --out another folder"
            )
        return taken

    def path(self, name: str) -> Path:
        """Where the file ``name`` of the run goes now (the staging folder until commit)."""
        return self.work / name

    def commit(self) -> Path:
        """Make the run in :attr:`work` the one in :attr:`target`; returns ``target``.

        A staged run replaces the earlier one by two renames (the earlier folder is retired,
        the staging folder takes its name); a process stopped between them is repaired by the
        next :class:`RunFolder` on the same target, which puts the earlier run back.
        """
        if not self.staged:
            return self.target
        retired = _retired(self.target)
        self.before_step("retire")
        shutil.rmtree(retired, ignore_errors=True)
        os.replace(self.target, retired)
        self.before_step("swap")
        os.replace(self.work, self.target)
        self.before_step("clean")
        shutil.rmtree(retired, ignore_errors=True)
        self.work = self.target
        self.staged = False
        return self.target


def _recover_swap(target: Path) -> None:
    """Undo a swap stopped halfway: the earlier run back in ``target`` (its staging dropped)."""
    retired = _retired(target)
    if retired.is_dir() and not target.exists():
        os.replace(retired, target)
    elif retired.is_dir():
        shutil.rmtree(retired, ignore_errors=True)
