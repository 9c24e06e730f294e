"""Which modules run compiled (mypyc, opt-in: ``make fast``) and a guard against stale builds.

``tools/build_compiled.py`` writes extension modules next to the hot modules' sources and
``_compiled.json``, the SHA-256 of each compiled source. At the package's import this module
checks them: if a source was edited after the build, a compiled file is missing, or
``COCARRY_PURE=1`` is set, every compiled module is bypassed (an import hook loads the ``.py``
instead), so an old build never shadows an edited source; a one-line notice says so.
"""

from __future__ import annotations

import hashlib
import importlib.abc
import importlib.machinery
import importlib.util
import json
import os
import sys
import sysconfig
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

_PACKAGE = Path(__file__).resolve().parent
_MANIFEST = _PACKAGE / "_compiled.json"
_EXT = sysconfig.get_config_var("EXT_SUFFIX") or ".so"

#: "compiled", or "pure" and why: shown by ``cocarry --version`` and the benchmarks.
STATUS = "pure"


def _source(name: str) -> Path:
    return _PACKAGE.joinpath(*name.split(".")[1:]).with_suffix(".py")


class _SourceFirst(importlib.abc.MetaPathFinder):
    """Imports the listed modules from their ``.py`` even where an extension module exists."""

    def __init__(self, names: set[str]) -> None:
        self.names = names

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname not in self.names:
            return None
        source = str(_source(fullname))
        loader = importlib.machinery.SourceFileLoader(fullname, source)
        return importlib.util.spec_from_file_location(fullname, source, loader=loader)


def _check() -> tuple[str, set[str]]:
    """(status, modules to load from source)."""
    if not _MANIFEST.exists():
        names = {
            "cocarry." + ".".join(p.relative_to(_PACKAGE).parts)[: -len(_EXT)]
            for p in _PACKAGE.rglob(f"*{_EXT}")
        }
        return ("pure" if not names else "pure (compiled modules without a manifest)"), names
    try:
        modules: dict[str, str] = json.loads(_MANIFEST.read_text())["modules"]
    except (OSError, ValueError, KeyError):
        return "pure (unreadable _compiled.json)", set()
    names = set(modules)
    if os.environ.get("COCARRY_PURE", "") not in ("", "0"):
        return "pure (COCARRY_PURE is set)", names
    for name, digest in sorted(modules.items()):
        source = _source(name)
        if not source.with_suffix(_EXT).exists():
            return f"pure ({name} is not compiled: run `make fast`)", names
        if not source.exists() or hashlib.sha256(source.read_bytes()).hexdigest() != digest:
            return f"pure (stale build: {name} edited since; run `make fast`)", names
    return "compiled", set()


def handle_signals() -> None:
    """Lets Python run its pending signal handlers (SIGINT's KeyboardInterrupt, SIGTERM's).

    The interpreter runs them on entering any Python function, so in Python this is a no-op;
    compiled (mypyc) code never does that itself, so a compiled loop calls this one, which
    stays interpreted (this module is never compiled).
    """


def _install() -> None:
    global STATUS
    STATUS, bypassed = _check()
    if bypassed:
        sys.meta_path.insert(0, _SourceFirst(bypassed))
        if STATUS.startswith("pure (stale") or "not compiled" in STATUS:
            print(f"cocarry: compiled modules not used: {STATUS[6:-1]}", file=sys.stderr)


_install()
