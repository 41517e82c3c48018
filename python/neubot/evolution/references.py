"""Functions named by where they can be imported from, so that a run store or a run file can hold them as
text instead of pickles: "package.module:function", or a functools.partial of one with plain keyword
values ({"function": "package.module:function", "keywords": {...}})."""

from __future__ import annotations

import functools
import importlib
import json


def _importable(f) -> str | None:
    """'module:qualname' when importing that gives back `f` itself, else None."""
    module, name = getattr(f, "__module__", None), getattr(f, "__qualname__", None)
    if not module or not name or "<" in name or module == "__main__":
        return None
    try:
        found = resolve(f"{module}:{name}", "")
    except ValueError:
        return None
    return f"{module}:{name}" if found is f else None


def reference(f, what: str):
    """The reference of callable `f` (see the module's docs); TypeError naming `what` when it has none."""
    if isinstance(f, functools.partial) and not f.args:
        name = _importable(f.func)
        try:
            keywords = json.loads(json.dumps(f.keywords))
        except (TypeError, ValueError):
            keywords = None
        if name is not None and keywords == f.keywords:
            return {"function": name, "keywords": keywords}
    else:
        name = _importable(f)
        if name is not None:
            return name
    raise TypeError(
        f"the {what} {f!r} cannot be stored by name: give a function defined at module level in an importable "
        "module (not a lambda, a local function or one in __main__), or a functools.partial of one with plain "
        "keyword values; or run the GA without a store"
    )


def resolve(ref, what: str):
    """The callable a reference names; ValueError naming `what` when it cannot be imported."""
    if isinstance(ref, dict) and set(ref) == {"function", "keywords"} and isinstance(ref["keywords"], dict):
        return functools.partial(resolve(ref["function"], what), **ref["keywords"])
    if not (isinstance(ref, str) and ref.count(":") == 1):
        raise ValueError(f"{what} must be 'package.module:function', got {ref!r}")
    module, _, name = ref.partition(":")
    try:
        f = importlib.import_module(module)
        for part in name.split("."):
            f = getattr(f, part)
    except (ImportError, AttributeError) as e:
        raise ValueError(f"{what} {ref!r}: cannot import it ({e})") from None
    if not callable(f):
        raise ValueError(f"{what} {ref!r} is not callable")
    return f
