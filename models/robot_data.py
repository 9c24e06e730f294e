"""What both model converters share: finding example-robot-data's files, writing MJCF."""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

#: Where the example-robot-data wheel (a cmeel wheel) installs its robots, in site-packages.
ROBOTS = Path("cmeel.prefix/share/example-robot-data/robots")


def find_robot_data(folder: str) -> Path:
    """The installed ``robots/<folder>`` of example-robot-data (e.g. ``talos_data``)."""
    for entry in sys.path:
        candidate = Path(entry) / ROBOTS / folder
        if candidate.is_dir():
            return candidate
    raise SystemExit("example-robot-data is not installed: run `uv sync` first")


def write_xml(root: ET.Element, path: Path, header: str) -> None:
    """Write ``root`` indented, under a one-line comment ``header``."""
    ET.indent(root, space="  ")
    text = ET.tostring(root, encoding="unicode")
    path.write_text(f"<!-- {header} -->\n{text}\n")
