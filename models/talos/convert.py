"""Derive the TALOS MJCF (``talos.xml``) from the URDF shipped by ``example-robot-data``.

Run from the repository root::

    uv run python models/talos/convert.py

What it does (see ``models/talos/README.md`` for the why):

* keeps the kinematic tree, link inertias (fixed links fused into their parent body with the
  parallel-axis theorem), joint axes, limits, damping and friction of ``talos_reduced.urdf``;
* locks the two gripper joints (the grasp is a weld constraint in the scene);
* keeps ``wrist_{left,right}_ft_link`` as separate, jointless bodies so that MuJoCo's
  ``force``/``torque`` sensors measure the wrench across the wrist sensor flange;
* turns every fused link frame into a site of the same name (soles, grippers, IMU, ...);
* adds one position actuator per joint, force limited by the URDF effort limit, control
  limited by the joint range, and the rotor inertia of the SRDF as joint armature;
* keeps the URDF velocity limit of each joint as a custom numeric ``velocity_limit:<joint>``;
* visual meshes only (no mesh collision); a box per foot from ``talos_reduced_box.urdf``;
* copies the visual meshes (Apache-2.0) next to the model;
* writes ``models/scene.xml``: floor, light, the robot, a free table and the partner's hands,
  with a ``half_sitting`` keyframe (from the SRDF) and a ``carry`` keyframe (arms forward,
  table held) computed with mink.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from robot_data import find_robot_data, write_xml  # noqa: E402  (models/robot_data.py)

MODELS = HERE.parent
URDF_NAME = "talos_reduced.urdf"
SRDF_NAME = "talos.srdf"

# Joints that become rigid: the gripper fingers are not simulated, the grasp is a weld.
LOCKED_JOINTS = ("gripper_left_joint", "gripper_right_joint")
# Fixed links kept as their own body: the force-torque sensor measures the wrench between
# this body (the sensor's tool side and the gripper) and its parent (the forearm).
KEPT_FIXED_LINKS = ("wrist_left_ft_link", "wrist_right_ft_link")
# Foot contact box, from the <collision> of leg_*_6_link in talos_reduced_box.urdf
# (0.21 x 0.13 x 0.02 m); placed so that its bottom face is the sole frame.
FOOT_BOX_SIZE_M = (0.21, 0.13, 0.02)
# Position-servo stiffness: the URDF effort limit is reached at this position error.
SATURATION_ERROR_RAD = 0.05
# Servo damping time constant: kv = kp * this.
DAMPING_TIME_S = 0.02
FOOT_FRICTION = (1.0, 0.005, 0.0001)
# Name prefix of the custom numerics holding the URDF velocity limit of each joint [rad/s].
VELOCITY_LIMIT_PREFIX = "velocity_limit:"


def quat_from_rpy(rpy: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw (fixed axes X, then Y, then Z) to a (w, x, y, z) quaternion."""
    r, p, y = rpy / 2.0
    qx = np.array([np.cos(r), np.sin(r), 0.0, 0.0])
    qy = np.array([np.cos(p), 0.0, np.sin(p), 0.0])
    qz = np.array([np.cos(y), 0.0, 0.0, np.sin(y)])
    return quat_mul(qz, quat_mul(qy, qx))


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def rotation_from_quat(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@dataclass
class Transform:
    """Rigid transform: position (m) and (w, x, y, z) quaternion of a child in a parent."""

    pos: np.ndarray = field(default_factory=lambda: np.zeros(3))
    quat: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0, 0.0]))

    @staticmethod
    def from_origin(origin: ET.Element | None) -> Transform:
        if origin is None:
            return Transform()
        xyz = np.array([float(v) for v in origin.get("xyz", "0 0 0").split()])
        rpy = np.array([float(v) for v in origin.get("rpy", "0 0 0").split()])
        return Transform(xyz, quat_from_rpy(rpy))

    def compose(self, child: Transform) -> Transform:
        rot = rotation_from_quat(self.quat)
        return Transform(self.pos + rot @ child.pos, quat_mul(self.quat, child.quat))


def fmt(values: np.ndarray | tuple[float, ...], digits: int = 6) -> str:
    out = []
    for v in values:
        s = f"{float(v):.{digits}f}".rstrip("0").rstrip(".")
        out.append("0" if s in ("-0", "") else s)
    return " ".join(out)


@dataclass
class MassPart:
    mass: float
    com: np.ndarray  # in the body frame [m]
    inertia: np.ndarray  # 3x3 about the CoM, in the body frame [kg m^2]


def combine(parts: list[MassPart]) -> MassPart | None:
    parts = [p for p in parts if p.mass > 0.0]
    if not parts:
        return None
    mass = sum(p.mass for p in parts)
    com = sum(p.mass * p.com for p in parts) / mass
    inertia = np.zeros((3, 3))
    for p in parts:
        d = p.com - com
        inertia += p.inertia + p.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return MassPart(mass, com, inertia)


class Converter:
    """URDF to MJCF conversion of one TALOS description."""

    def __init__(self, urdf_path: Path, srdf_path: Path) -> None:
        self.urdf_dir = urdf_path.parent.parent
        root = ET.parse(urdf_path).getroot()
        self.links = {link.get("name"): link for link in root.findall("link")}
        self.joints = root.findall("joint")
        self.children: dict[str, list[ET.Element]] = {}
        child_links = set()
        for joint in self.joints:
            parent = joint.find("parent").get("link")  # type: ignore[union-attr]
            self.children.setdefault(parent, []).append(joint)
            child_links.add(joint.find("child").get("link"))  # type: ignore[union-attr]
        roots = [name for name in self.links if name not in child_links]
        if len(roots) != 1:
            raise SystemExit(f"expected one root link, found {roots}")
        self.root_link = roots[0]
        self.armature = self._read_armature(srdf_path)
        self.half_sitting = self._read_half_sitting(srdf_path)
        self.meshes: dict[str, tuple[str, str]] = {}  # mesh name -> (relative file, scale)
        self.actuated: list[ET.Element] = []

    @staticmethod
    def _read_armature(srdf_path: Path) -> dict[str, float]:
        root = ET.parse(srdf_path).getroot()
        out = {}
        for joint in root.iter("joint"):
            if joint.get("gear_ratio") is not None:
                out[joint.get("name", "")] = float(joint.get("mass", "0")) * (
                    float(joint.get("gear_ratio", "1")) ** 2
                )
        return out

    @staticmethod
    def _read_half_sitting(srdf_path: Path) -> dict[str, list[float]]:
        root = ET.parse(srdf_path).getroot()
        for state in root.iter("group_state"):
            if state.get("name") == "half_sitting":
                return {
                    j.get("name", ""): [float(v) for v in j.get("value", "").split()]
                    for j in state.findall("joint")
                }
        raise SystemExit("no half_sitting group_state in the SRDF")

    # --- body building -------------------------------------------------------------------

    def _mesh_name(self, filename: str, scale: str) -> str:
        rel = filename.split("talos_data/", 1)[1]
        stem = rel.replace("meshes/", "").rsplit(".", 1)[0].replace("/", "_")
        sx, sy, sz = (float(v) for v in scale.split())
        name = stem if sy > 0 else stem + "_mirror"
        self.meshes[name] = (rel, fmt((sx, sy, sz)))
        return name

    def _add_link_content(
        self, body: ET.Element, link_name: str, frame: Transform, mass_parts: list[MassPart]
    ) -> None:
        link = self.links[link_name]
        inertial = link.find("inertial")
        if inertial is not None:
            t = frame.compose(Transform.from_origin(inertial.find("origin")))
            i = inertial.find("inertia")
            assert i is not None
            ixx, iyy, izz, ixy, ixz, iyz = (
                float(i.get(k, "0")) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
            )
            local = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
            rot = rotation_from_quat(t.quat)
            mass = float(inertial.find("mass").get("value"))  # type: ignore[union-attr]
            mass_parts.append(MassPart(mass, t.pos, rot @ local @ rot.T))
        for visual in link.findall("visual"):
            t = frame.compose(Transform.from_origin(visual.find("origin")))
            geometry = visual.find("geometry")
            assert geometry is not None
            geom = ET.Element("geom", {"class": "visual", "pos": fmt(t.pos), "quat": fmt(t.quat)})
            mesh = geometry.find("mesh")
            box = geometry.find("box")
            cylinder = geometry.find("cylinder")
            if mesh is not None:
                geom.set("type", "mesh")
                geom.set(
                    "mesh", self._mesh_name(mesh.get("filename", ""), mesh.get("scale", "1 1 1"))
                )
            elif box is not None:
                size = np.array([float(v) for v in box.get("size", "").split()]) / 2
                geom.set("type", "box")
                geom.set("size", fmt(size))
            elif cylinder is not None:
                geom.set("type", "cylinder")
                geom.set(
                    "size",
                    fmt(
                        (float(cylinder.get("radius", "0")), float(cylinder.get("length", "0")) / 2)
                    ),
                )
            else:
                continue
            body.append(geom)

    def _build_body(
        self, body: ET.Element, link_name: str, frame: Transform, parts: list[MassPart]
    ) -> None:
        """Fill ``body`` with ``link_name`` placed at ``frame`` and its fixed children."""
        self._add_link_content(body, link_name, frame, parts)
        if link_name.endswith("_sole_link"):
            side = "left" if "left" in link_name else "right"
            half = np.array(FOOT_BOX_SIZE_M) / 2
            centre = frame.compose(Transform(np.array([0.0, 0.0, half[2]])))
            body.append(
                ET.Element(
                    "geom",
                    {
                        "name": f"{side}_foot",
                        "class": "foot",
                        "pos": fmt(centre.pos),
                        "quat": fmt(centre.quat),
                        "size": fmt(half),
                    },
                )
            )
        for joint in self.children.get(link_name, []):
            child = joint.find("child").get("link")  # type: ignore[union-attr]
            origin = frame.compose(Transform.from_origin(joint.find("origin")))
            jtype = joint.get("type")
            name = joint.get("name", "")
            if jtype == "fixed" and child in KEPT_FIXED_LINKS:
                sub = ET.SubElement(
                    body, "body", {"name": child, "pos": fmt(origin.pos), "quat": fmt(origin.quat)}
                )
                sub_parts: list[MassPart] = []
                ET.SubElement(sub, "site", {"name": child.replace("_link", ""), "class": "frame"})
                self._build_body(sub, child, Transform(), sub_parts)
                self._finish_body(sub, sub_parts)
            elif jtype == "fixed" or name in LOCKED_JOINTS:
                body.append(
                    ET.Element(
                        "site",
                        {
                            "name": child,
                            "class": "frame",
                            "pos": fmt(origin.pos),
                            "quat": fmt(origin.quat),
                        },
                    )
                )
                self._build_body(body, child, origin, parts)
            elif jtype == "revolute":
                sub = ET.SubElement(
                    body, "body", {"name": child, "pos": fmt(origin.pos), "quat": fmt(origin.quat)}
                )
                axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])  # type: ignore[union-attr]
                limit = joint.find("limit")
                dynamics = joint.find("dynamics")
                attrs = {
                    "name": name,
                    "axis": fmt(axis),
                    "range": fmt((float(limit.get("lower")), float(limit.get("upper"))), 12),  # type: ignore[union-attr,arg-type]
                    "armature": fmt((self.armature.get(name, 0.0),)),
                }
                if dynamics is not None:
                    attrs["damping"] = fmt((float(dynamics.get("damping", "0")),))
                    attrs["frictionloss"] = fmt((float(dynamics.get("friction", "0")),))
                ET.SubElement(sub, "joint", attrs)
                self.actuated.append(joint)
                sub_parts = []
                self._build_body(sub, child, Transform(), sub_parts)
                self._finish_body(sub, sub_parts)
            else:
                raise SystemExit(f"unsupported joint type {jtype} for {name}")

    @staticmethod
    def _finish_body(body: ET.Element, parts: list[MassPart]) -> None:
        total = combine(parts)
        if total is None:
            return
        i = total.inertia
        inertial = ET.Element(
            "inertial",
            {
                "pos": fmt(total.com),
                "mass": fmt((total.mass,)),
                "fullinertia": fmt((i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]), 9),
            },
        )
        body.insert(0, inertial)

    @staticmethod
    def _add_hand_sites(base: ET.Element) -> None:
        """A ``{side}_hand`` site at the centroid of the three fingertips: the grasp point."""
        for side in ("left", "right"):
            body = base.find(f".//body[@name='wrist_{side}_ft_link']")
            if body is None:
                raise SystemExit(f"no wrist_{side}_ft_link body")
            tips = [
                np.array(
                    [
                        float(v)
                        for v in body.find(f"site[@name='gripper_{side}_fingertip_{i}_link']")
                        .get("pos")
                        .split()
                    ]
                )  # type: ignore[union-attr]
                for i in (1, 2, 3)
            ]
            gripper = body.find(f"site[@name='gripper_{side}_base_link']")
            assert gripper is not None
            body.append(
                ET.Element(
                    "site",
                    {
                        "name": f"{side}_hand",
                        "class": "frame",
                        "pos": fmt(np.mean(tips, axis=0)),
                        "quat": gripper.get("quat", "1 0 0 0"),
                    },
                )
            )

    # --- model ---------------------------------------------------------------------------

    def mjcf(self) -> ET.Element:
        mujoco = ET.Element("mujoco", {"model": "talos"})
        ET.SubElement(mujoco, "compiler", {"angle": "radian", "autolimits": "true"})
        default = ET.SubElement(ET.SubElement(mujoco, "default"), "default", {"class": "talos"})
        ET.SubElement(default, "joint", {"type": "hinge"})
        ET.SubElement(default, "site", {"size": "0.01", "group": "4", "rgba": "1 0 0 1"})
        visual = ET.SubElement(default, "default", {"class": "visual"})
        ET.SubElement(
            visual,
            "geom",
            {
                "contype": "0",
                "conaffinity": "0",
                "group": "2",
                "density": "0",
                "rgba": "0.7 0.7 0.72 1",
            },
        )
        frame = ET.SubElement(default, "default", {"class": "frame"})
        ET.SubElement(frame, "site", {"size": "0.01", "group": "4"})
        foot = ET.SubElement(default, "default", {"class": "foot"})
        ET.SubElement(
            foot,
            "geom",
            {
                "type": "box",
                "contype": "2",
                "conaffinity": "1",
                "condim": "3",
                "group": "3",
                "density": "0",
                "friction": fmt(FOOT_FRICTION),
                "rgba": "0.2 0.2 0.2 0.5",
            },
        )
        asset = ET.SubElement(mujoco, "asset")
        worldbody = ET.SubElement(mujoco, "worldbody")
        height = self.half_sitting["root_joint"][2]
        base = ET.SubElement(
            worldbody,
            "body",
            {"name": self.root_link, "pos": fmt((0.0, 0.0, height)), "childclass": "talos"},
        )
        ET.SubElement(base, "freejoint", {"name": "root_joint"})
        ET.SubElement(base, "site", {"name": "base", "class": "frame"})
        parts: list[MassPart] = []
        self._build_body(base, self.root_link, Transform(), parts)
        self._finish_body(base, parts)
        self._add_hand_sites(base)
        for name, (rel, scale) in sorted(self.meshes.items()):
            ET.SubElement(asset, "mesh", {"name": name, "file": rel, "scale": scale})
        actuator = ET.SubElement(mujoco, "actuator")
        for joint in self.actuated:
            name = joint.get("name", "")
            limit = joint.find("limit")
            assert limit is not None
            effort = float(limit.get("effort", "0"))
            kp = effort / SATURATION_ERROR_RAD
            ET.SubElement(
                actuator,
                "position",
                {
                    "name": name,
                    "joint": name,
                    "kp": fmt((kp,), 3),
                    "kv": fmt((kp * DAMPING_TIME_S,), 3),
                    "forcerange": fmt((-effort, effort)),
                    "ctrlrange": fmt(
                        (float(limit.get("lower", "0")), float(limit.get("upper", "0"))), 12
                    ),
                },
            )
        # the URDF's joint velocity limits, which MJCF has no attribute for: the IK reads
        # them (``velocity_limit:<joint>``) and keeps the joints' speed within them
        custom = ET.SubElement(mujoco, "custom")
        for joint in self.actuated:
            limit = joint.find("limit")
            assert limit is not None
            ET.SubElement(
                custom,
                "numeric",
                {
                    "name": f"{VELOCITY_LIMIT_PREFIX}{joint.get('name', '')}",
                    "data": fmt((float(limit.get("velocity", "0")),)),
                },
            )
        sensor = ET.SubElement(mujoco, "sensor")
        for side in ("left", "right"):
            site = f"wrist_{side}_ft"
            ET.SubElement(sensor, "force", {"name": f"{site}_force", "site": site})
            ET.SubElement(sensor, "torque", {"name": f"{site}_torque", "site": site})
        ET.SubElement(sensor, "gyro", {"name": "imu_gyro", "site": "imu_link"})
        ET.SubElement(sensor, "accelerometer", {"name": "imu_accelerometer", "site": "imu_link"})
        ET.SubElement(
            sensor,
            "framequat",
            {"name": "imu_orientation", "objtype": "site", "objname": "imu_link"},
        )
        return mujoco

    def copy_meshes(self, destination: Path) -> None:
        for rel, _ in self.meshes.values():
            target = destination / rel.replace("meshes/", "")
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(self.urdf_dir / rel, target)


def find_talos_data() -> Path:
    return find_robot_data("talos_data")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--talos-data", type=Path, default=None, help="talos_data folder")
    args = parser.parse_args(argv)
    data = args.talos_data or find_talos_data()
    converter = Converter(data / "robots" / URDF_NAME, data / "srdf" / SRDF_NAME)
    root = converter.mjcf()
    mesh_dir = HERE / "meshes"
    if mesh_dir.exists():
        shutil.rmtree(mesh_dir)
    converter.copy_meshes(mesh_dir)
    write_xml(
        root,
        HERE / "talos.xml",
        f"Generated by models/talos/convert.py from example-robot-data {URDF_NAME}; do not edit.",
    )
    from scene_builder import write_scene

    write_scene(MODELS / "scene.xml", converter.half_sitting)
    print(f"wrote {HERE / 'talos.xml'} and {MODELS / 'scene.xml'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
