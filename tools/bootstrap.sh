#!/bin/sh
# Print the path of a `uv` to use, installing one into the project's own tool folder if needed.
#
#   tools/bootstrap.sh            -> prints e.g. /path/to/cocarry/.tools/venv/bin/uv
#
# Order: $UV if set; a `uv` already on PATH; .tools/venv/bin/uv; otherwise a new virtual
# environment .tools/venv made with $PYTHON (default python3) and `pip install uv` inside it.
# Nothing is installed into the system's Python or into an active virtual environment, so this
# works on a stock Debian/Ubuntu Python (PEP 668, "externally managed").
# Messages go to stderr; only the path goes to stdout.
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
tools="$here/.tools"
venv="$tools/venv"
python=${PYTHON:-python3}
say() { printf 'bootstrap: %s\n' "$*" >&2; }
fail() { printf 'bootstrap: error: %s\n' "$*" >&2; exit 2; }

if [ -n "${UV:-}" ]; then
  command -v "$UV" >/dev/null 2>&1 || fail "UV=$UV is not an executable"
  command -v "$UV"
  exit 0
fi
if command -v uv >/dev/null 2>&1; then
  command -v uv
  exit 0
fi
if [ -x "$venv/bin/uv" ]; then
  printf '%s\n' "$venv/bin/uv"
  exit 0
fi

# The interpreter: present, and new enough for the project (pyproject.toml: >= 3.11).
command -v "$python" >/dev/null 2>&1 ||
  fail "no '$python' found: install Python 3.11 or newer (Debian/Ubuntu: apt-get install python3 python3-venv), or set PYTHON=/path/to/python3.11"
version=$("$python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
"$python" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)' ||
  fail "$python is Python $version; cocarry needs Python 3.11 or newer: install one and run again with PYTHON=/path/to/python3.11"

say "no uv found: installing it into $venv (a virtual environment of $python $version; nothing system-wide)"
mkdir -p "$tools"
rm -rf "$venv"
if "$python" -m venv "$venv" >/dev/null 2>"$tools/venv.err"; then
  "$venv/bin/python" -m pip install --disable-pip-version-check --progress-bar on "uv>=0.4" >&2 ||
    fail "pip could not install uv into $venv (is https://pypi.org reachable?)"
elif "$python" -m venv --without-pip "$venv" >/dev/null 2>&1 &&
  "$python" -m pip --version >/dev/null 2>&1; then
  # Debian/Ubuntu without python3-venv (no ensurepip): the system's pip installs into the venv.
  say "(no ensurepip: using the system's pip with --python $venv/bin/python)"
  "$python" -m pip --python "$venv/bin/python" install --disable-pip-version-check "uv>=0.4" >&2 ||
    fail "pip could not install uv into $venv (is https://pypi.org reachable?)"
else
  cat "$tools/venv.err" >&2
  rm -rf "$venv"
  fail "$python cannot make a virtual environment (its 'venv'/'ensurepip' module is missing): on Debian/Ubuntu run 'apt-get install python3-venv' (or python$version-venv), or install uv yourself (https://docs.astral.sh/uv/)"
fi
rm -f "$tools/venv.err"
[ -x "$venv/bin/uv" ] || fail "uv was installed but $venv/bin/uv is missing"
say "uv $("$venv/bin/uv" --version | cut -d' ' -f2) installed in $venv"
printf '%s\n' "$venv/bin/uv"
