"""Derive the human figure MJCF (``human.xml``) from the URDF shipped by ``example-robot-data``.

Run from the repository root::

    uv run python models/human/convert.py

What it does (see ``models/human/README.md`` for the why):

* keeps the kinematic tree of ``human_description/robots/human.urdf``: each real link (one with
  an inertial or a visual) becomes a body; the massless ``*_virtual*`` links between the
  hinges of a multi-axis joint (hip Z-X-Y, shoulder Z-X-Y, ...) are collapsed, their hinges
  stacked in the body of the real link, in the URDF's order (MuJoCo applies the joints of a
  body in sequence, as the URDF chain does when the intermediate origins are the identity,
  which is checked);
* keeps the link frames of the URDF (ISB convention: X forward, Y up, Z to the right); the
  root body ``middle_pelvis`` gets a free joint ``root_joint`` and, in ``qpos0``, the rotation
  to MuJoCo's Z-up world (X forward, Y left, Z up), standing with its soles on the floor;
* keeps the link inertias of the URDF (the asset is a valid standalone model), the joint
  axes and limits; no actuators;
* visual meshes only (``contype = conaffinity = 0``, group 1), with the URDF's per-axis mesh
  scale and colours; copies the meshes used (BSD-2-Clause) next to the model;
* adds a site ``{side}_grip`` in each hand (the centre of the hand mesh's bounding box: where
  the figure holds the table) and ``{side}_sole`` under each foot (the foot mesh's lowest
  point, below the middle of its bounding box).
"""

from __future__ import annotations

import argparse
import shutil
import struct
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from robot_data import find_robot_data, write_xml  # noqa: E402  (models/robot_data.py)

URDF_RELATIVE = Path("robots/human.urdf")
PACKAGE_PREFIX = "package://example-robot-data/robots/human_description/"
# ISB link frames (X forward, Y up, Z right) to MuJoCo's world (X forward, Y left, Z up):
# a quarter turn about X.
ROOT_QUAT = (np.sqrt(0.5), np.sqrt(0.5), 0.0, 0.0)
ROOT_ROTATION = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
SIDES = ("left", "right")


def fmt(values: np.ndarray | tuple[float, ...] | list[float], digits: int = 6) -> str:
    """Space-separated numbers, trailing zeros dropped."""
    out = []
    for v in values:
        s = f"{float(v):.{digits}f}".rstrip("0").rstrip(".")
        out.append("0" if s in ("-0", "") else s)
    return " ".join(out)


def floats(text: str | None, default: str) -> np.ndarray:
    return np.array([float(v) for v in (text or default).split()])


def stl_bounds(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(min, max) corner of the vertices of a binary STL file, in its own units."""
    blob = path.read_bytes()
    (count,) = struct.unpack("<I", blob[80:84])
    if len(blob) != 84 + 50 * count:
        raise SystemExit(f"{path}: not a binary STL file")
    record = np.dtype([("normal", "<3f4"), ("vertices", "<9f4"), ("attribute", "<u2")])
    vertices = np.frombuffer(blob, dtype=record, count=count, offset=84)["vertices"]
    points = vertices.reshape(-1, 3).astype(float)
    return points.min(axis=0), points.max(axis=0)


@dataclass(frozen=True)
class Hinge:
    name: str
    axis: np.ndarray
    lower: float
    upper: float


@dataclass(frozen=True)
class Visual:
    mesh: str  # asset name
    pos: np.ndarray
    rgba: str


class Converter:
    """URDF to MJCF conversion of the example-robot-data human model."""

    def __init__(self, package_dir: Path) -> None:
        self.package_dir = package_dir
        root = ET.parse(package_dir / URDF_RELATIVE).getroot()
        self.colors = {
            m.get("name", ""): m.find("color").get("rgba", "")  # type: ignore[union-attr]
            for m in root.findall("material")
        }
        self.links = {link.get("name", ""): link for link in root.findall("link")}
        self.child_joints: dict[str, list[ET.Element]] = {}
        children = set()
        for joint in root.findall("joint"):
            if joint.get("type") != "revolute":
                raise SystemExit(f"joint {joint.get('name')}: only revolute joints are expected")
            parent = joint.find("parent").get("link", "")  # type: ignore[union-attr]
            self.child_joints.setdefault(parent, []).append(joint)
            children.add(joint.find("child").get("link"))  # type: ignore[union-attr]
        roots = [name for name in self.links if name not in children]
        if len(roots) != 1:
            raise SystemExit(f"expected one root link, found {roots}")
        self.root_link = roots[0]
        # mesh asset name -> (source file relative to the package, scale)
        self.meshes: dict[str, tuple[str, str]] = {}
        self.mesh_bounds: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    # --- URDF reading --------------------------------------------------------------------

    def is_virtual(self, link: str) -> bool:
        element = self.links[link]
        return element.find("inertial") is None and element.find("visual") is None

    @staticmethod
    def origin(element: ET.Element) -> tuple[np.ndarray, np.ndarray]:
        origin = element.find("origin")
        if origin is None:
            return np.zeros(3), np.zeros(3)
        return floats(origin.get("xyz"), "0 0 0"), floats(origin.get("rpy"), "0 0 0")

    def collapse(self, joint: ET.Element) -> tuple[np.ndarray, list[Hinge], str]:
        """Offset, hinges and real child link of the chain starting at ``joint``."""
        offset, rpy = self.origin(joint)
        if np.any(rpy):
            raise SystemExit(f"joint {joint.get('name')}: rotated origins are not expected")
        hinges = []
        while True:
            limit = joint.find("limit")
            hinges.append(
                Hinge(
                    joint.get("name", ""),
                    floats(joint.find("axis").get("xyz"), "1 0 0"),  # type: ignore[union-attr]
                    float(limit.get("lower", "0")) if limit is not None else 0.0,
                    float(limit.get("upper", "0")) if limit is not None else 0.0,
                )
            )
            child = joint.find("child").get("link", "")  # type: ignore[union-attr]
            if not self.is_virtual(child):
                return offset, hinges, child
            following = self.child_joints.get(child, [])
            if len(following) != 1:
                raise SystemExit(f"virtual link {child} must have exactly one child joint")
            joint = following[0]
            xyz, rpy = self.origin(joint)
            if np.any(xyz) or np.any(rpy):
                raise SystemExit(f"joint {joint.get('name')}: a virtual link's joint must be at 0")

    def visuals(self, link: str) -> list[Visual]:
        out = []
        for visual in self.links[link].findall("visual"):
            xyz, rpy = self.origin(visual)
            if np.any(rpy):
                raise SystemExit(f"link {link}: rotated visuals are not expected")
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                raise SystemExit(f"link {link}: only mesh visuals are expected")
            filename = mesh.get("filename", "")
            if not filename.startswith(PACKAGE_PREFIX):
                raise SystemExit(f"link {link}: unexpected mesh path {filename}")
            source = filename.removeprefix(PACKAGE_PREFIX)
            scale = mesh.get("scale", "1 1 1")
            name = self.mesh_name(source, scale)
            material = visual.find("material")
            rgba = self.colors.get(material.get("name", "") if material is not None else "", "")
            out.append(Visual(name, xyz, rgba or "0.5 0.5 0.5 1"))
        return out

    def mesh_name(self, source: str, scale: str) -> str:
        stem = Path(source).stem
        for name, known in self.meshes.items():
            if known == (source, scale):
                return name
        name = stem if stem not in self.meshes else f"{stem}_{len(self.meshes)}"
        self.meshes[name] = (source, scale)
        low, high = stl_bounds(self.package_dir / source)
        factor = floats(scale, "1 1 1")
        self.mesh_bounds[name] = (low * factor, high * factor)
        return name

    # --- MJCF writing --------------------------------------------------------------------

    def mjcf(self) -> ET.Element:
        mujoco = ET.Element("mujoco", model="human")
        ET.SubElement(
            mujoco,
            "compiler",
            angle="radian",
            meshdir="meshes",
            autolimits="true",
            # the clavicle inertia of the URDF violates A + B >= C
            balanceinertia="true",
        )
        default = ET.SubElement(ET.SubElement(mujoco, "default"), "default", {"class": "human"})
        ET.SubElement(default, "geom", type="mesh", contype="0", conaffinity="0", group="1")
        ET.SubElement(default, "joint", type="hinge")
        world = ET.SubElement(mujoco, "worldbody")
        root = ET.SubElement(world, "body", name=self.root_link, childclass="human")
        ET.SubElement(root, "freejoint", name="root_joint")
        self.fill(root, self.root_link)
        # stand on the floor: the sole sites' height below the pelvis with every joint at 0
        sole = self.standing_offset(f"{SIDES[0]}_sole")
        height = -float((ROOT_ROTATION @ sole)[2])
        root.attrib = {
            "name": self.root_link,
            "childclass": "human",
            "pos": fmt([0.0, 0.0, height]),
            "quat": fmt(ROOT_QUAT, 12),
        }
        asset = ET.Element("asset")
        for name, (source, scale) in self.meshes.items():
            ET.SubElement(asset, "mesh", name=name, file=Path(source).name, scale=scale)
        mujoco.insert(2, asset)
        return mujoco

    def fill(self, body: ET.Element, link: str) -> None:
        inertial = self.links[link].find("inertial")
        if inertial is not None:
            xyz, rpy = self.origin(inertial)
            if np.any(rpy):
                raise SystemExit(f"link {link}: rotated inertia frames are not expected")
            i = inertial.find("inertia").attrib  # type: ignore[union-attr]
            full = [float(i[k]) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")]
            ET.SubElement(
                body,
                "inertial",
                pos=fmt(xyz),
                mass=fmt([float(inertial.find("mass").get("value", "0"))]),  # type: ignore[union-attr]
                fullinertia=fmt(full, 9),
            )
        for visual in self.visuals(link):
            ET.SubElement(
                body,
                "geom",
                name=f"{link}_{visual.mesh}",
                mesh=visual.mesh,
                pos=fmt(visual.pos),
                rgba=visual.rgba,
            )
        self.add_sites(body, link)
        for joint in self.child_joints.get(link, []):
            offset, hinges, child = self.collapse(joint)
            element = ET.SubElement(body, "body", name=child, pos=fmt(offset))
            for hinge in hinges:
                ET.SubElement(
                    element,
                    "joint",
                    name=hinge.name,
                    axis=fmt(hinge.axis),
                    range=fmt([hinge.lower, hinge.upper], 9),
                )
            self.fill(element, child)

    def add_sites(self, body: ET.Element, link: str) -> None:
        for side in SIDES:
            if link == f"{side}_hand":
                low, high = self.mesh_bounds[self.visuals(link)[0].mesh]
                centre = 0.5 * (low + high)
                ET.SubElement(body, "site", name=f"{side}_grip", pos=fmt(centre), size="0.01")
            if link == f"{side}_foot":
                low, high = self.mesh_bounds[self.visuals(link)[0].mesh]
                centre = 0.5 * (low + high)
                sole = [centre[0], low[1], centre[2]]
                ET.SubElement(body, "site", name=f"{side}_sole", pos=fmt(sole), size="0.01")

    def standing_offset(self, site: str) -> np.ndarray:
        """Position of a site in the root link's frame with every joint at 0."""

        def search(link: str, offset: np.ndarray) -> np.ndarray | None:
            side = site.split("_", 1)[0]
            if site == f"{side}_sole" and link == f"{side}_foot":
                low, high = self.mesh_bounds[self.visuals(link)[0].mesh]
                centre = 0.5 * (low + high)
                return offset + np.array([centre[0], low[1], centre[2]])
            for joint in self.child_joints.get(link, []):
                step, _, child = self.collapse(joint)
                found = search(child, offset + step)
                if found is not None:
                    return found
            return None

        found = search(self.root_link, np.zeros(3))
        if found is None:
            raise SystemExit(f"no site {site}")
        return found

    def copy_meshes(self, destination: Path) -> None:
        destination.mkdir(parents=True, exist_ok=True)
        for source, _ in self.meshes.values():
            shutil.copyfile(self.package_dir / source, destination / Path(source).name)


def find_human_description() -> Path:
    return find_robot_data("human_description")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument(
        "--human-description", type=Path, default=None, help="human_description folder"
    )
    parser.add_argument(
        "--output-dir", type=Path, default=HERE, help="where to write human.xml and meshes/"
    )
    args = parser.parse_args(argv)
    package_dir = args.human_description or find_human_description()
    out = args.output_dir.resolve()
    out.mkdir(parents=True, exist_ok=True)
    converter = Converter(package_dir)
    root = converter.mjcf()
    mesh_dir = out / "meshes"
    if mesh_dir.exists():
        shutil.rmtree(mesh_dir)
    converter.copy_meshes(mesh_dir)
    write_xml(
        root,
        out / "human.xml",
        "Generated by models/human/convert.py from example-robot-data "
        f"human_description/{URDF_RELATIVE.as_posix()}; do not edit.",
    )
    print(f"wrote {out / 'human.xml'} and {len(converter.meshes)} meshes in {mesh_dir}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
