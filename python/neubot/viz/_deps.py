"""Optional dependencies of neubot.viz, imported only when a view is made (import neubot stays fast)."""

from __future__ import annotations

import importlib


def require(module: str, package: str | None = None):
    """Import `module`, or say which extra brings it."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise ImportError(f"this view needs {package or module.split('.')[0]}: pip install 'neubot[viz]'") from e
