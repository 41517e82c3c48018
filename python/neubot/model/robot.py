"""The robot spec: modules, the joints between their faces, and the controller. Plain data.

A Robot pickles, compares by value and round-trips through JSON; it holds no simulation state
(that lives in the C++ World for one episode). Face numbering follows thesis Fig. 11.2.
"""

from __future__ import annotations

import copy
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from neubot import _core
from neubot._io import read_text, write_text_atomic
from neubot.brains.spreading import check_links
from neubot.formats.robot_json import check_robot_dict
from neubot.formats.structure_file import dumps_structure, parse_structure
from neubot.model import geometry as geo
from neubot.model.controllers import Controller, controller_from_dict
from neubot.model.parts import Joint, Sensor, check_module, check_sensor, make_module
from neubot.model.polarity import NAMES, polarity_code
from neubot.sim.episode_spec import episode_spec


@dataclass
class Robot:
    modules: list = field(default_factory=list)
    joints: list = field(default_factory=list)
    controller: Controller | None = None
    links: list = field(default_factory=list)  # oscillator couplings (pairs of actuated-joint indices)
    # Magnet ring polarities at the start, {(module, face): (inner, outer)} as codes (neubot.model.polarity);
    # faces not listed attract (they matter only with Settings.magnets, and for undocking).
    polarity: dict = field(default_factory=dict)
    sensors: list = field(default_factory=list)  # Sensor, in the order of the controller's feedback gains

    # --- building ------------------------------------------------------------------------------------
    def add_module(self, **module) -> int:
        """Add a free module; returns its index. Keywords: the fields of neubot.Module (position,
        orientation, velocity, angular_velocity, mass (None: neutral buoyancy), side, external_force,
        external_torque), checked by parts.make_module."""
        i = len(self.modules)
        self.modules.append(make_module(i, **module))
        return i

    def attach(
        self, parent: int, parent_face: int, child: int, child_face: int = 0, offset: float = 0.0, actuated: bool = True
    ) -> int:
        """Dock `child` to `parent`, moving the child so that the two faces meet; returns the joint index.

        The child takes the parent's orientation, turned by the shortest rotation that makes its face
        `child_face` look back at the parent, then by `offset` radians about the parent face's normal.
        """
        self._check_module(parent, "parent")
        self._check_module(child, "child")
        self._check_face(parent, parent_face)
        self._check_face(child, child_face)
        if parent == child:
            raise ValueError(f"module {parent}: cannot be attached to itself")
        for m, f in ((parent, parent_face), (child, child_face)):
            other = self.neighbour(m, f)
            if other is not None:
                raise ValueError(f"module {m}, face {f}: already holds module {other}")
        if _has_cycle(len(self.modules), self.joints + [Joint(parent, parent_face, child, child_face)]):
            raise ValueError(f"modules {parent} and {child} are already connected: a joint would close a cycle")
        p, c = self.modules[parent], self.modules[child]
        n_local = geo.FACE_NORMALS[parent_face]
        turn = geo.turn_face_onto(geo.FACE_NORMALS[child_face], -n_local)
        spin = geo.quat_from_axis_angle(n_local, offset)
        q = geo.quat_multiply(p.orientation, geo.quat_multiply(spin, turn))
        n_world = geo.face_normal_world(p.orientation, parent_face)
        c.orientation = tuple(float(x) for x in geo.quat_normalize(q))
        c.position = tuple(float(x) for x in np.asarray(p.position) + n_world * (p.side + c.side) / 2.0)
        self.joints.append(Joint(parent, parent_face, child, child_face, float(offset), bool(actuated)))
        return len(self.joints) - 1

    def grow(
        self, parent: int, parent_face: int, offset: float = 0.0, actuated: bool = True, child_face: int = 0, **module
    ) -> int:
        """Add a new module docked by its face `child_face` (0, as in the thesis) to `parent`; returns it."""
        self._check_module(parent, "parent")  # before the new module is counted in the message
        child = self.add_module(**module)
        try:
            self.attach(parent, parent_face, child, child_face, offset, actuated)
        except ValueError:
            self.modules.pop()
            raise
        return child

    def add_sensor(self, module: int, face: int, kind: str = "light", range: float = 1.0, occlusion: bool = False):
        """Put a "light" or "proximity" sensor on a free face (see Sensor); returns its index. A face that
        holds a neighbour is refused: the neighbour would cover it."""
        self._check_module(module, "sensor's")
        self._check_face(module, face)
        s = Sensor(int(module), int(face), kind, range, occlusion)
        self._check_sensor(len(self.sensors), s)
        for k, other in enumerate(self.sensors):
            if other.name == s.name:
                raise ValueError(f"module {module}, face {face}: already has a {kind} sensor (sensor {k})")
        self.sensors.append(s)
        return len(self.sensors) - 1

    @property
    def sensor_names(self) -> list[str]:
        return [s.name for s in self.sensors]

    def _check_sensor(self, k, s):
        check_sensor(k, s)
        other = self.neighbour(s.module, s.face)
        if other is not None:
            raise ValueError(
                f"sensor {k} (module {s.module}, face {s.face}): the face holds module {other}, which would cover it"
            )

    def set_polarity(self, module: int, face: int, inner: str = "attract", outer: str = "attract") -> None:
        """Set the polarity of the inner and outer magnet rings of a face at the start of a run
        ("attract", "neutral" or "repel"; ch. 3.1.2). Controllers may change it during the run."""
        self._check_module(module, "module")
        self._check_face(module, face)
        where = f"module {module}, face {face}"
        codes = (polarity_code(inner, f"{where}: inner ring"), polarity_code(outer, f"{where}: outer ring"))
        key = (int(module), int(face))
        if codes == (1, 1):
            self.polarity.pop(key, None)
        else:
            self.polarity[key] = codes

    def polarity_of(self, module: int) -> list[int]:
        """The 12 ring codes of a module, [face * 2 + ring] (ring 0 inner, 1 outer), as the core takes them."""
        codes = [1] * 12
        for f in range(6):
            codes[2 * f : 2 * f + 2] = self.polarity.get((module, f), (1, 1))
        return codes

    def with_controller(self, controller) -> Robot:
        """A copy of this robot driven by `controller`."""
        r = self.copy()
        r.controller = controller
        return r

    def copy(self) -> Robot:
        return copy.deepcopy(self)

    # --- queries -------------------------------------------------------------------------------------
    @property
    def n_modules(self) -> int:
        return len(self.modules)

    @property
    def actuated_joints(self) -> list[int]:
        return [k for k, j in enumerate(self.joints) if j.actuated]

    def neighbour(self, module: int, face: int):
        """The module docked on this face, or None."""
        for j in self.joints:
            if (j.parent, j.parent_face) == (module, face):
                return j.child
            if (j.child, j.child_face) == (module, face):
                return j.parent
        return None

    def face_towards(self, module: int, direction) -> int:
        """The face of `module` whose outward normal points most nearly along the world `direction`."""
        self._check_module(module, "module")
        return geo.face_towards(self.modules[module].orientation, direction)

    def _check_module(self, i, what):
        if not isinstance(i, (int, np.integer)) or not 0 <= i < len(self.modules):
            raise ValueError(f"{what} module {i!r} does not exist (the robot has {len(self.modules)} modules)")

    def _check_face(self, module, face):
        if not isinstance(face, (int, np.integer)) or not 0 <= face <= 5:
            raise ValueError(f"module {module}: face {face!r} does not exist (faces are 0 to 5, Fig. 11.2)")

    # --- validation ----------------------------------------------------------------------------------
    def validate(self, settings=None, allow_overlap: bool = False) -> None:
        """Raise ValueError naming the module and face for anything a simulation cannot build.

        Checks faces and indices, that no face holds two modules, that joints form no cycle, that docked
        faces meet (centres within 1% of the side, normals opposite), and, unless allow_overlap, that no two
        modules interpenetrate (the same test that gives the status "stacked" in simulate).
        """
        if not self.modules:
            raise ValueError("the robot has no module")
        for i, m in enumerate(self.modules):  # fields may have been set after add_module checked them
            check_module(i, m)
        used: dict[tuple[int, int], int] = {}
        parent_of: dict[int, list[int]] = {}
        for k, j in enumerate(self.joints):
            for role, m, f in (("parent", j.parent, j.parent_face), ("child", j.child, j.child_face)):
                self._check_module(m, f"joint {k}: {role}")
                self._check_face(m, f)
                if (m, f) in used:
                    raise ValueError(f"module {m}, face {f}: holds two modules (joints {used[(m, f)]} and {k})")
                used[(m, f)] = k
            if j.parent == j.child:
                raise ValueError(f"joint {k}: module {j.parent} is attached to itself")
            parent_of.setdefault(j.child, []).append(k)
        if _has_cycle(len(self.modules), self.joints):
            raise ValueError("the joints form a cycle: a Neubot robot is a tree (thesis 11.5)")
        for k, j in enumerate(self.joints):
            self._check_faces_meet(k, j)
        check_links(len(self.actuated_joints), self.links)
        names = set()
        for k, s in enumerate(self.sensors):
            self._check_module(s.module, f"sensor {k}:")
            self._check_face(s.module, s.face)
            self._check_sensor(k, s)
            if s.name in names:
                raise ValueError(f"module {s.module}, face {s.face}: two {s.kind} sensors")
            names.add(s.name)
        for (m, f), codes in self.polarity.items():
            self._check_module(m, "polarity: module")
            self._check_face(m, f)
            if len(codes) != 2 or any(c not in NAMES for c in codes):
                raise ValueError(f"module {m}, face {f}: polarity codes must be 1, 0 or -1, got {codes!r}")
        if not allow_overlap:
            pairs = self.overlaps(settings)
            if pairs:
                a, b = pairs[0]
                raise ValueError(
                    f"modules {a} and {b} overlap (stacked at the same place); {len(pairs)} overlapping pair(s) in all"
                )

    def _check_faces_meet(self, k, j):
        p, c = self.modules[j.parent], self.modules[j.child]
        np_ = geo.face_normal_world(p.orientation, j.parent_face)
        nc = geo.face_normal_world(c.orientation, j.child_face)
        cp = np.asarray(p.position) + np_ * p.side / 2
        cc = np.asarray(c.position) + nc * c.side / 2
        tol = 0.01 * min(p.side, c.side)
        if np.linalg.norm(cp - cc) > tol or np_ @ nc > -0.9999:
            raise ValueError(
                f"joint {k}: module {j.parent} face {j.parent_face} and module {j.child} "
                f"face {j.child_face} do not meet"
            )

    def overlaps(self, settings=None) -> list[tuple[int, int]]:
        """Pairs of modules whose collision shapes interpenetrate (docked pairs excepted)."""
        return [(int(a), int(b)) for a, b in _core.find_overlaps(episode_spec(self, settings, 0.0, 1.0))]

    def __repr__(self) -> str:  # a summary: to_dict() holds the data
        rigid = sum(not j.actuated for j in self.joints)
        controller = type(self.controller).__name__ if self.controller is not None else None
        return (
            f"<Robot: {len(self.modules)} modules, {len(self.joints)} joints ({rigid} rigid), "
            f"{len(self.links)} links, controller {controller}>"
        )

    # --- files ---------------------------------------------------------------------------------------
    def to_dict(self) -> dict:
        d = {
            "format": "neubot-robot",
            "version": 1,
            "modules": [_plain(asdict(m)) for m in self.modules],
            "joints": [asdict(j) for j in self.joints],
            "controller": None if self.controller is None else self.controller.to_dict(),
            "links": [list(l) for l in self.links],
        }
        if self.polarity:  # only when set: robots without magnets keep their JSON (and hash)
            d["polarity"] = [[m, f, NAMES[i], NAMES[o]] for (m, f), (i, o) in sorted(self.polarity.items())]
        if self.sensors:  # absent when empty: robots without sensors keep their JSON (and hashes)
            d["sensors"] = [asdict(s) for s in self.sensors]
        return d

    @classmethod
    def from_dict(cls, d: dict, name: str = "<dict>") -> Robot:
        check_robot_dict(d, name)
        r = cls()
        try:
            for m in d["modules"]:
                r.add_module(**m)
            r.joints = [Joint(**j) for j in d["joints"]]
            r.controller = controller_from_dict(d.get("controller"))
            r.links = [tuple(l) for l in d.get("links", [])]
            for m, f, inner, outer in d.get("polarity", []):
                r.set_polarity(m, f, inner, outer)
            r.sensors = [Sensor(**s) for s in d.get("sensors", [])]
        except (TypeError, KeyError, ValueError) as e:
            raise ValueError(f"{name}: {e}") from None
        return r

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=1)

    @classmethod
    def from_json(cls, text: str, name: str = "<json>") -> Robot:
        try:
            d = json.loads(text)
        except json.JSONDecodeError as e:
            raise ValueError(f"{name}:{e.lineno}: invalid JSON ({e.msg})") from None
        return cls.from_dict(d, name)

    def __hash__(self):
        return hash(self.to_json())

    def save(self, path) -> Path:
        """Write to `path`: JSON for .json, else the thesis's structure format (Tables A.2 / A.3)."""
        path = Path(path)
        if path.suffix.lower() == ".json":
            return write_text_atomic(path, self.to_json())
        if self.sensors:
            raise ValueError(f"{path}: the thesis's structure format has no sensors; save the robot as .json")
        return write_text_atomic(path, dumps_structure(self))

    @classmethod
    def load(cls, path, settings=None) -> Robot:
        """Read a robot from JSON (.json) or the thesis's structure format, and validate it."""
        path = Path(path)
        text = read_text(path, "robot file")
        if path.suffix.lower() == ".json":
            robot = cls.from_json(text, str(path))
        else:
            modules, joints, links = parse_structure(text, str(path))
            robot = cls(modules=modules, joints=joints, links=links)
        try:
            robot.validate(settings)
        except ValueError as e:
            raise ValueError(f"{path}: {e}") from None
        return robot


def _has_cycle(n_modules: int, joints) -> bool:
    """Whether the joints, as edges between modules, close a loop (union-find)."""
    root = list(range(n_modules))

    def find(i):
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i

    for j in joints:
        a, b = find(j.parent), find(j.child)
        if a == b:
            return True
        root[a] = b
    return False


def _plain(d: dict) -> dict:
    """Vectors as lists of floats, so that equal robots give equal JSON (and hashes)."""
    return {k: [float(x) for x in v] if isinstance(v, (tuple, list)) else v for k, v in d.items()}
