"""Simulation settings: every variable of thesis Table A.4, with the thesis's values as defaults.

Settings files use the thesis grammar (Table A.1)::

    #name=real      anything after the number is ignored
    $name=string    anything after the first word is ignored

Other lines are ignored. Names may be the thesis's (``c_D``, ``Neubot_MU``, ``jointForceLimit``, ...) or
the field names of :class:`Settings`; unknown names are reported with a warning naming file and line.
"""
from __future__ import annotations

import dataclasses
import math
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from ._io import write_text_atomic


def _f(default, thesis=None, doc=""):
    return field(default=default, metadata={"thesis": thesis, "doc": doc})


@dataclass
class Settings:
    # Physics simulation (Table A.4)
    dt: float = _f(0.0075, "dt", "time step of the simulation [s]")
    g: float = _f(9.81, "g", "gravitational acceleration [m/s^2]")
    rho: float = _f(1000.0, "rho", "density of the fluid [kg/m^3]")
    c_d: float = _f(1.0, "c_D", "dimensionless translational drag coefficient")
    c_t: float = _f(1.0, "c_T", "dimensionless rotational drag coefficient")
    # Contact between modules
    p_magnet: float = _f(9.0, "p_magnet", "maximum force of a magnet [N]")
    module_mu: float = _f(0.4, "Neubot_MU", "friction coefficient of the module")
    module_bounce: float = _f(0.0, "Neubot_EPSN", "bounce constant")
    module_cfm: float = _f(0.15, "Neubot_CFM", "CFM of module contacts")
    module_erp: float = _f(0.2, "Neubot_ERP", "ERP of module contacts")
    joint_force_limit: float = _f(11.0, "jointForceLimit", "a joint breaks above this constraint force [N]")
    world_cfm: float = _f(0.001, "World_CFM", "global CFM")
    world_erp: float = _f(0.2, "World_ERP", "global ERP")
    # Motors (ch. 6.6)
    kp: float = _f(0.1, "KP", "PID proportional gain")
    ki: float = _f(0.0001, "KI", "PID integral gain")
    kd: float = _f(0.07, "KD", "PID derivative gain")
    force: float = _f(5.0, "force", "C: the PID's response is multiplied by this factor")
    # Genetic algorithm (Table A.4; 'variable' in the thesis, here the values of ch. 11.4)
    encode_pmut: bool = _f(False, "encode_pmut", "evolve the mutation parameters during co-evolution")
    max_depth: int = _f(15, "max_depth", "maximum depth of the tree genome")
    max_modules: int = _f(15, "max_modules", "maximum number of modules of a robot")
    init_modules: int = _f(5, "init_modules", "maximum number of modules in the first generation")
    type_osc: int = _f(2, "type_osc", "2: oscillators, 3: continuous rotation")
    rot_vel: float = _f(0.4, "rot_vel", "torque of continuous rotation [N m]")
    # What the thesis leaves implicit
    # The side of each module belongs to the robot (as in the thesis's structure files): see Robot.add_module.
    module_mass: float | None = _f(None, None, "mass of modules that set none [kg]; None: neutral, rho * side^3")
    seabed: bool = _f(True, None, "simulate a horizontal seabed plane")
    seabed_z: float = _f(-1.0, None, "height of the seabed [m]; robots start above it")
    surface_z: float = _f(10.0, None, "height of the water surface, read by the depth sensor [m]")
    max_angular_speed: float = _f(30.0, None, "guard of ch. 11.3: a faster module ends the episode [rad/s]")
    guard_interval: float = _f(1.0, None, "how often the angular-speed guard looks [s]")
    box_ratio: float = _f(0.7, None, "cross-section of each of the three collision boxes / side (ch. 6.2)")
    shape: str = _f("", "shape", "Wavefront .obj file for the collision shape; empty: three boxes")

    def __post_init__(self):
        self.validate()

    def validate(self) -> None:
        positive = ("dt", "guard_interval", "max_angular_speed")
        for name in positive:
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"Settings.{name} must be a positive number, got {v!r}")
        non_negative = ("g", "rho", "c_d", "c_t", "kp", "ki", "kd", "force", "module_mu", "module_bounce",
                        "module_cfm", "module_erp", "world_cfm", "world_erp", "joint_force_limit")
        for name in non_negative:
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and not math.isnan(v) and v >= 0):
                raise ValueError(f"Settings.{name} must be a number >= 0, got {v!r}")
        if self.module_mass is not None and not self.module_mass > 0:
            raise ValueError(f"Settings.module_mass must be positive or None, got {self.module_mass!r}")
        if not 0 < self.box_ratio <= 1:
            raise ValueError(f"Settings.box_ratio must be in (0, 1], got {self.box_ratio!r}")

    def mass_for(self, side: float) -> float:
        """Mass of a module of this side that sets none: module_mass, or neutral buoyancy."""
        return self.module_mass if self.module_mass is not None else self.rho * side**3

    def replace(self, **changes) -> "Settings":
        return dataclasses.replace(self, **changes)

    # --- files (thesis Table A.1) ------------------------------------------------------------------
    @classmethod
    def load(cls, path) -> "Settings":
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as e:
            raise OSError(f"{path}: cannot read the settings file ({e.strerror})") from e
        settings = cls.parse(text, name=str(path))
        if settings.shape and not Path(settings.shape).is_absolute():  # relative to the settings file
            settings.shape = str(path.parent / settings.shape)
        return settings

    @classmethod
    def parse(cls, text: str, name: str = "<settings>") -> "Settings":
        fields = {f.name: f for f in dataclasses.fields(cls)}
        by_thesis = {f.metadata["thesis"]: f.name for f in fields.values() if f.metadata["thesis"]}
        values = {}
        for lineno, line in enumerate(text.splitlines(), start=1):
            m = re.match(r"\s*([#$])\s*([A-Za-z_]\w*)\s*=\s*(\S*)", line)
            if not m:
                continue
            kind, key, raw = m.groups()
            where = f"{name}:{lineno}"
            fname = by_thesis.get(key, key if key in fields else None)
            if fname is None:
                warnings.warn(f"{where}: unknown setting '{key}' ignored", stacklevel=2)
                continue
            if kind == "$":
                if fields[fname].type not in ("str", str):
                    raise ValueError(f"{where}: '{key}' is a number: write it as #{key}=value")
                values[fname] = raw
                continue
            num = re.match(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", raw)
            if not num:
                raise ValueError(f"{where}: '{key}' needs a real number, got '{raw}'")
            values[fname] = _convert(fields[fname], float(num.group(0)), where, key)
        try:
            return cls(**values)
        except ValueError as e:
            raise ValueError(f"{name}: {e}") from None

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
        return value != 0
    if kind.startswith("int"):
        if value != int(value):
            raise ValueError(f"{where}: '{key}' must be an integer, got {value}")
        return int(value)
    return value
