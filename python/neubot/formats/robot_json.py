"""Types of every field of a JSON robot (Robot.to_dict's form), checked before anything is built from it.

JSON gives no line per value, so messages name the file and the field's path ("modules[2].mass").
Values are checked for range where they are built (Robot.add_module, the controllers, Robot.validate).
"""

from __future__ import annotations

import dataclasses

from neubot._types import is_finite_real, is_int

_MODULE_VECTORS = {
    "position": 3,
    "orientation": 4,
    "velocity": 3,
    "angular_velocity": 3,
    "external_force": 3,
    "external_torque": 3,
}
_JOINT_INTS = ("parent", "parent_face", "child", "child_face")
# Controller fields that hold integers or integer tuples (the rest of a tuple field holds reals): the
# types are the controller dataclasses' annotations, the bounds theirs (neubot.model.controllers).
_INT_TUPLES = {"motoneurons", "directions", "faces", "modules", "actuated"}
_COUPLING = ("int", "int", "int", "int", "real")  # (from_osc, source, to_osc, target, weight)
_INT_RANGES = {"seed": (0, 2**64)}  # [lo, hi); every other integer is a C++ int (indices, counts, flags)
_INT32 = (-(2**31), 2**31)


class _Bad(ValueError):
    pass


def _fits(v, name: str = "") -> bool:
    lo, hi = _INT_RANGES.get(name, _INT32)
    return is_int(v) and lo <= v < hi


def _need(ok: bool, path: str, what: str, v) -> None:
    if not ok:
        raise _Bad(f"{path} must be {what}, got {v!r}")


def _object(d, path: str, required=(), optional=()) -> None:
    _need(isinstance(d, dict), path, "an object", d)
    for k in required:
        if k not in d:
            raise _Bad(f'{path} has no "{k}"')
    unknown = sorted(set(d) - set(required) - set(optional))
    if unknown:
        raise _Bad(f'{path}: unknown field "{unknown[0]}"')


def _list(v, path: str) -> list:
    _need(isinstance(v, list), path, "a list", v)
    return v


def _module(m, path: str) -> None:
    _object(m, path, optional=(*_MODULE_VECTORS, "mass", "side"))
    for k, n in _MODULE_VECTORS.items():
        if k in m:
            v = m[k]
            _need(
                isinstance(v, list) and len(v) == n and all(is_finite_real(x) for x in v),
                f"{path}.{k}",
                f"a list of {n} finite numbers",
                v,
            )
    if m.get("mass") is not None:
        _need(is_finite_real(m["mass"]), f"{path}.mass", "null or a finite number", m["mass"])
    if "side" in m:
        _need(is_finite_real(m["side"]), f"{path}.side", "a finite number", m["side"])


def _joint(j, path: str) -> None:
    _object(j, path, required=("parent", "parent_face", "child"), optional=("child_face", "offset", "actuated"))
    for k in _JOINT_INTS:
        if k in j:
            _need(_fits(j[k]), f"{path}.{k}", "an integer (a C++ int)", j[k])
    if "offset" in j:
        _need(is_finite_real(j["offset"]), f"{path}.offset", "a finite number", j["offset"])
    if "actuated" in j:
        _need(isinstance(j["actuated"], bool), f"{path}.actuated", "true or false", j["actuated"])


def _controller(c, path: str) -> None:
    from neubot.model.controllers import _KINDS

    _need(isinstance(c, dict), path, "null or an object", c)
    cls = _KINDS.get(c.get("kind"))
    if cls is None:
        raise _Bad(f"{path}.kind: unknown controller kind {c.get('kind')!r}; known: {sorted(_KINDS)}")
    if not dataclasses.is_dataclass(cls):
        return  # a registered class of another shape checks its own fields
    fields = {f.name: f for f in dataclasses.fields(cls)}
    required = [
        n for n, f in fields.items() if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    ]
    _object(c, path, required=("kind", *required), optional=fields)
    for name, v in c.items():
        if name == "kind":
            continue
        kind, where = str(fields[name].type), f"{path}.{name}"
        if name == "base":  # a schedule's joint controller
            if v is not None:
                _controller(v, where)
        elif name == "parts":  # a scene's controllers
            for k, c in enumerate(_list(v, where)):
                if c is not None:
                    _controller(c, f"{where}[{k}]")
        elif name == "commands":
            for k, row in enumerate(_list(v, where)):
                _command(row, f"{where}[{k}]")
        elif name == "couplings":
            for k, row in enumerate(_list(v, where)):
                _need(
                    isinstance(row, list)
                    and len(row) == 5
                    and all(_fits(x) if t == "int" else is_finite_real(x) for x, t in zip(row, _COUPLING)),
                    f"{where}[{k}]",
                    "[from_osc, source, to_osc, target, weight] (four integers, a number)",
                    row,
                )
        elif kind == "tuple":
            ints = name in _INT_TUPLES
            _need(
                all(_fits(x) if ints else is_finite_real(x) for x in _list(v, where)),
                where,
                "a list of integers" if ints else "a list of finite numbers",
                v,
            )
        elif kind == "int":
            lo, hi = _INT_RANGES.get(name, _INT32)
            _need(_fits(v, name), where, f"an integer in [{lo}, {hi})", v)
        elif kind == "int | None":
            _need(v is None or _fits(v), where, "null or an integer", v)
        elif kind == "float | None":
            _need(v is None or is_finite_real(v), where, "null or a finite number", v)
        elif kind == "float":
            _need(is_finite_real(v), where, "a finite number", v)
        elif kind == "bool":
            _need(isinstance(v, bool), where, "true or false", v)
        elif kind == "str":
            _need(isinstance(v, str), where, "a string", v)


def _sensor(s, path: str) -> None:
    _object(s, path, required=("module", "face"), optional=("kind", "range", "occlusion"))
    _need(_fits(s["module"]), f"{path}.module", "an integer", s["module"])
    _need(_fits(s["face"]), f"{path}.face", "an integer", s["face"])
    if "kind" in s:
        _need(isinstance(s["kind"], str), f"{path}.kind", '"light" or "proximity"', s["kind"])
    if "range" in s:
        _need(is_finite_real(s["range"]), f"{path}.range", "a finite number", s["range"])
    if "occlusion" in s:
        _need(isinstance(s["occlusion"], bool), f"{path}.occlusion", "true or false", s["occlusion"])


def _command(c, path: str) -> None:
    from neubot.model.controllers import Command

    fields = {f.name: str(f.type) for f in dataclasses.fields(Command)}
    _object(c, path, required=("t", "kind", "module"), optional=fields)
    for name, v in c.items():
        kind = fields[name]
        if kind == "str":
            _need(isinstance(v, str), f"{path}.{name}", "a string", v)
        elif kind.startswith("int"):
            _need(_fits(v) or (v is None and "None" in kind), f"{path}.{name}", "an integer", v)
        else:
            _need(is_finite_real(v), f"{path}.{name}", "a finite number", v)


def check_robot_dict(d, name: str) -> None:
    """Raise ValueError("NAME: field ...") for a field of the wrong type."""
    try:
        _need(isinstance(d, dict), "the top level", "an object", type(d).__name__)
        if d.get("format") != "neubot-robot":
            raise _Bad('not a neubot robot (no "format": "neubot-robot")')
        _object(
            d,
            "the robot",
            required=("format", "modules", "joints"),
            optional=("version", "controller", "links", "polarity", "sensors"),
        )
        for k, m in enumerate(_list(d["modules"], "modules")):
            _module(m, f"modules[{k}]")
        for k, j in enumerate(_list(d["joints"], "joints")):
            _joint(j, f"joints[{k}]")
        if d.get("controller") is not None:
            _controller(d["controller"], "controller")
        for k, s in enumerate(_list(d.get("sensors", []), "sensors")):
            _sensor(s, f"sensors[{k}]")
        for k, link in enumerate(_list(d.get("links", []), "links")):
            _need(
                isinstance(link, list) and len(link) == 2 and all(_fits(x) for x in link),
                f"links[{k}]",
                "a pair of oscillator indices",
                link,
            )
        for k, row in enumerate(_list(d.get("polarity", []), "polarity")):
            _need(
                isinstance(row, list)
                and len(row) == 4
                and _fits(row[0])
                and _fits(row[1])
                and all(isinstance(x, str) for x in row[2:]),
                f"polarity[{k}]",
                '[module, face, inner, outer] (two integers, two of "attract", "neutral", "repel")',
                row,
            )
    except _Bad as e:
        raise ValueError(f"{name}: {e}") from None
