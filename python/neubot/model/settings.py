"""Simulation settings: every variable of thesis Table A.4, with the thesis's values as defaults.

Settings files use the thesis grammar (Table A.1)::

    #name=real      anything after the number is ignored
    $name=string    anything after the first word is ignored

Other lines are ignored. Names may be the thesis's (``c_D``, ``Neubot_MU``, ``jointForceLimit``, ...) or
the field names of :class:`Settings`; unknown names are reported with a warning naming file and line.
Table A.4's genetic-algorithm variables (max_depth, max_modules, init_modules, encode_pmut, type_osc,
rot_vel) describe the genome, not the physics: a settings file that names them gets a warning saying
where they belong (a run file's [genome] table, or nb.TreeGenome's options), and they are ignored.
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from neubot import _core
from neubot._io import read_text, write_text_atomic
from neubot._types import is_int, is_real
from neubot._warnings import warn

_TYPE_CHECKS = {  # field annotation -> (test, what the value must be)
    "float": (is_real, "a real number"),
    "float | None": (lambda v: v is None or is_real(v), "None or a real number"),
    "int": (is_int, "an integer"),
    "bool": (lambda v: isinstance(v, bool), "True or False"),
    "str": (lambda v: isinstance(v, str), "a string"),
}


# Table A.4's GA variables -> where they belong now (they were Settings fields before neubot 0.2).
GENOME_VARIABLES = {
    "max_depth": "[genome] max_depth",
    "max_modules": "[genome] max_modules",
    "init_modules": "[genome] init_modules",
    "encode_pmut": "[genome] encode_pmut",
    "type_osc": '[genome] controller ("cpg" for 2, "rotation" for 3)',
    "rot_vel": "[genome] rot_torque with rot_drive = 'torque' (Table A.4's reading), or rot_speed [rad/s]",
}


def _f(default, thesis=None, doc=""):
    return field(default=default, metadata={"thesis": thesis, "doc": doc})


def _physics(name, thesis=None, doc=""):
    """A field the C++ physics reads (cpp/neubot/fields.hpp), with the default written there."""
    return _f(_core.PhysicsSettings.defaults[name], thesis, doc)


@dataclass
class Settings:
    # Physics simulation (Table A.4)
    dt: float = _physics("dt", "dt", "time step of the simulation [s]")
    g: float = _physics("g", "g", "gravitational acceleration [m/s^2]")
    rho: float = _physics("rho", "rho", "density of the fluid [kg/m^3]")
    c_d: float = _physics("c_d", "c_D", "dimensionless translational drag coefficient")
    c_t: float = _physics("c_t", "c_T", "dimensionless rotational drag coefficient")
    # Contact between modules
    p_magnet: float = _physics("p_magnet", "p_magnet", "force of a magnet ring pair at touching distance [N]")
    module_mu: float = _physics("module_mu", "Neubot_MU", "friction coefficient of the module")
    module_bounce: float = _physics("module_bounce", "Neubot_EPSN", "bounce constant")
    module_cfm: float = _physics("module_cfm", "Neubot_CFM", "CFM of module contacts")
    module_erp: float = _physics("module_erp", "Neubot_ERP", "ERP of module contacts")
    module_contacts: int = _physics(
        "module_contacts",
        None,
        "most contact points kept between two modules (the deepest, then the most spread), each point's CFM "
        "scaled so the patch keeps its stiffness; 0: all of ODE's, up to 36 (docs/physics.md)",
    )
    joint_force_limit: float = _physics(
        "joint_force_limit", "jointForceLimit", "a joint breaks above this constraint force [N]"
    )
    world_cfm: float = _physics("world_cfm", "World_CFM", "global CFM")
    world_erp: float = _physics("world_erp", "World_ERP", "global ERP")
    # Motors (ch. 6.6)
    kp: float = _physics("kp", "KP", "PID proportional gain")
    ki: float = _physics("ki", "KI", "PID integral gain")
    kd: float = _physics("kd", "KD", "PID derivative gain")
    force: float = _physics("force", "force", "C: the PID's response is multiplied by this factor")
    motor: str = _physics(
        "motor", None, "how the PID reads K_D and K_I: 'literal' (as printed) or 'per_step' (docs/physics.md)"
    )
    joint_break: str = _physics(
        "joint_break",
        None,
        "which force breaks a joint above joint_force_limit: 'total' (its magnitude) or 'separating' (the "
        "part pulling the modules apart, ch. 6.4's words; docs/physics.md)",
    )
    joint_break_after: float = _physics(
        "joint_break_after", None, "joints cannot break before this time [s] (0: from the start; docs/physics.md)"
    )
    # What the thesis leaves implicit
    # The side of each module belongs to the robot (as in the thesis's structure files): see Robot.add_module.
    module_mass: float | None = _f(None, None, "mass of modules that set none [kg]; None: neutral, rho * side^3")
    seabed: bool = _physics("seabed", None, "simulate a horizontal seabed plane")
    seabed_z: float = _physics("seabed_z", None, "height of the seabed [m]; robots start above it")
    surface_z: float = _physics("surface_z", None, "height of the water surface, read by the depth sensor [m]")
    max_angular_speed: float = _physics(
        "max_angular_speed", None, "guard of ch. 11.3: a faster module ends the episode [rad/s]"
    )
    guard_interval: float = _physics("guard_interval", None, "how often the angular-speed guard looks [s]")
    box_ratio: float = _physics(
        "box_ratio", None, "cross-section of each of the three collision boxes / side (ch. 6.2)"
    )
    merge_rigid: bool = _physics(
        "merge_rigid",
        None,
        "modules joined by rigid joints move as one body (fast; those joints never break); "
        "False: ODE fixed joints, which break above joint_force_limit like hinges (ch. 6.4)",
    )
    dense_joints: int = _physics(
        "dense_joints",
        None,
        "a world with more joints than this steps with ODE's iterative QuickStep instead of the exact dense "
        "solve, whose cost grows with the cube of the joints: big docked clusters (docs/physics.md)",
    )
    dense_contacts: int = _physics(
        "dense_contacts",
        None,
        "a step with more contact points than this steps with QuickStep too: for heaps of lone modules, "
        "where 100 serves (docs/physics.md); 0 (the default): contacts do not choose the solver",
    )
    quick_iterations: int = _physics("quick_iterations", None, "QuickStep's iterations per step")
    solver: str = _physics(
        "solver",
        None,
        "which step solves the constraints: 'ode' (ODE's dense solve, the default) or 'tree' (the same "
        "equations along the joint tree in linear time, contacts in a small LCP: equal to 'ode' to rounding "
        "but where ODE's LCP solver fails, Trajectory.lcp_errors; Trajectory.tree_steps; docs/physics.md)",
    )
    cpg_dt: float = _f(
        0.0025,
        None,
        "the oscillators' RK4 step [s] for every CpgController whose dt is None (its default): 0.0025 by "
        "default, three a physics step; 0.0075, one, as Table A.4's single time step reads, at a third of the "
        "network's cost and a few parts in a thousand of the fitness (docs/oscillators.md, 'The network's "
        "step'); a step longer than the physics step is cut to it; at least 1e-6 s",
    )
    shape: str = _f("", "shape", "Wavefront .obj file for the collision shape; empty: three boxes")
    # Reconfiguration (ch. 3.1, 6.4): magnets, docking, jets, ballast (docs/physics.md, "Magnets")
    magnets: bool = _physics("magnets", None, "magnetic faces and docking during the run; off in Part II")
    magnet_depth: float = _physics("magnet_depth", None, "ring centres behind their face [m]; d_0 = 2 depth")
    magnet_range: float = _physics("magnet_range", None, "radius of a ring's sphere of action [m]")
    dock_distance: float = _physics("dock_distance", None, "face centres closer than this dock [m]")
    dock_angle: float = _physics("dock_angle", None, "face normals opposite within this angle dock [rad]")
    jet_max_thrust: float = _physics("jet_max_thrust", None, "maximum thrust of one of the eight jets [N]")
    ballast: float = _physics("ballast", None, "centre of mass below the centre [m]: keeps a module upright")

    def __post_init__(self):
        self.validate()

    def validate(self) -> None:
        """Raise ValueError naming the field ("Settings.kp ...") for a value of the wrong type or range.

        The physics fields are checked by the C++ core (the bounds within which ODE cannot fail, see
        docs/physics.md), the rest here.
        """
        for f in dataclasses.fields(self):
            test, what = _TYPE_CHECKS[str(f.type)]  # annotations are strings (from __future__)
            if not test(getattr(self, f.name)):
                raise ValueError(f"Settings.{f.name} must be {what}, got {getattr(self, f.name)!r}")
        b = _core.BOUNDS
        low = _core.CpgSpec.bounds["dt"][1]  # the CPG's own step's bound (fields.hpp)
        if not (math.isfinite(self.cpg_dt) and self.cpg_dt >= low):
            raise ValueError(f"Settings.cpg_dt must be finite and at least {low:g} s, got {self.cpg_dt!r}")
        if self.module_mass is not None and not b["min_mass"] <= self.module_mass <= b["max_mass"]:
            raise ValueError(
                f"Settings.module_mass must be None or in [{b['min_mass']:g}, {b['max_mass']:g}] kg, "
                f"got {self.module_mass!r}"
            )
        # An integer beyond C's int cannot reach check_physics (the binding refuses it with a TypeError that
        # names no field): its bound is said here, in the words check_physics uses.
        for name, (kind, low, high) in _core.PhysicsSettings.bounds.items():
            value = getattr(self, name)
            if kind == "closed" and is_int(value) and not low <= value <= high:
                raise ValueError(f"Settings.{name} must be in [{low:g}, {high:g}], got {value!r}")
        _core.check_physics(self.physics_spec())

    def physics_spec(self):
        """The C++ PhysicsSettings: the fields the physics reads."""
        ps = _core.PhysicsSettings()
        for name in _core.PhysicsSettings.fields:
            setattr(ps, name, getattr(self, name))
        return ps

    def mass_for(self, side: float) -> float:
        """Mass of a module of this side that sets none: module_mass, or neutral buoyancy."""
        if self.module_mass is not None:
            return self.module_mass
        try:
            return self.rho * side**3
        except OverflowError:  # a side far out of bounds, set behind the checks: refused later, by name
            return math.inf

    def replace(self, **changes) -> Settings:
        return dataclasses.replace(self, **changes)

    # --- files (thesis Table A.1) ------------------------------------------------------------------
    @classmethod
    def load(cls, path) -> Settings:
        path = Path(path)
        settings = cls.parse(read_text(path, "settings file"), name=str(path))
        if settings.shape and not Path(settings.shape).is_absolute():  # relative to the settings file
            settings.shape = str(path.parent / settings.shape)
        return settings

    @classmethod
    def parse(cls, text: str, name: str = "<settings>") -> Settings:
        fields = {f.name: f for f in dataclasses.fields(cls)}
        by_thesis = {f.metadata["thesis"]: f.name for f in fields.values() if f.metadata["thesis"]}
        values: dict[str, Any] = {}
        lines: dict[str, int] = {}
        for lineno, line in enumerate(text.splitlines(), start=1):
            m = re.match(r"\s*([#$])\s*([A-Za-z_]\w*)\s*=\s*(\S*)", line)
            if not m:
                continue
            kind, key, raw = m.groups()
            where = f"{name}:{lineno}"
            fname = by_thesis.get(key, key if key in fields else None)
            if key in GENOME_VARIABLES:
                warn(
                    f"{where}: '{key}' is a genome option, not a setting: it is ignored here; set it as "
                    f"{GENOME_VARIABLES[key]} of a run file, or as nb.TreeGenome's option"
                )
                continue
            if fname is None:
                warn(f"{where}: unknown setting '{key}' ignored")
                continue
            lines[fname] = lineno
            is_str = fields[fname].type in ("str", str)
            if kind == "$":
                if not is_str:
                    raise ValueError(f"{where}: '{key}' is a number: write it as #{key}=value")
                values[fname] = raw
                continue
            if is_str:
                raise ValueError(f"{where}: '{key}' is a string: write it as ${key}=value")
            # a number, or inf (what dumps() writes for an unbreakable task's joint_force_limit)
            num = re.match(r"[-+]?((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|inf\b)", raw)
            if not num:
                raise ValueError(f"{where}: '{key}' needs a real number, got '{raw}'")
            values[fname] = _convert(fields[fname], float(num.group(0)), where, key)
        try:
            return cls(**values)
        except ValueError as e:  # name the line of the field the message is about
            field_name = re.match(r"Settings\.(\w+)", str(e))
            at = lines.get(field_name.group(1)) if field_name else None
            raise ValueError(f"{name}:{at}: {e}" if at else f"{name}: {e}") from None

    def dumps(self) -> str:
        lines = ["Neubot settings (thesis Table A.1 grammar: #name=real, $name=string; the rest is ignored)"]
        for f in dataclasses.fields(self):
            key = f.metadata["thesis"] or f.name
            v = getattr(self, f.name)
            if v is None:
                lines.append(f"unset: {key} ({f.metadata['doc']})")
            elif isinstance(v, str):
                if v:
                    lines.append(f"${key}={v}   {f.metadata['doc']}")
            else:
                lines.append(f"#{key}={float(v)!r}   {f.metadata['doc']}")
        return "\n".join(lines) + "\n"

    def save(self, path) -> Path:
        return write_text_atomic(path, self.dumps())


def _convert(f: dataclasses.Field, value: float, where: str, key: str):
    kind = f.type if isinstance(f.type, str) else f.type.__name__
    if kind == "bool":
        if value not in (0, 1):
            raise ValueError(f"{where}: '{key}' is a switch: 0 or 1, got {value:g}")
        return value != 0
    if kind.startswith("int"):
        if not (math.isfinite(value) and value == int(value)):
            raise ValueError(f"{where}: '{key}' must be an integer, got {value:g}")
        return int(value)
    return value
