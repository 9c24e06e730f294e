"""``python -m cocarry.web``: the same as ``cocarry serve``."""

from __future__ import annotations

import argparse
import logging
import sys

from cocarry.web.serve import add_serve_arguments, serve_command


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cocarry serve", description=__doc__)
    add_serve_arguments(parser)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    return serve_command(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
