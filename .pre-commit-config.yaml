# pre-commit install   (once; then these run on every commit). The hooks are the tools pinned in
# pyproject.toml's test extra, run from .venv, so nothing is downloaded: scripts/lint.sh runs the same.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check --fix
        language: system
        types_or: [python, jupyter]
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/ruff format
        language: system
        types_or: [python, jupyter]
      - id: clang-format
        name: clang-format
        entry: .venv/bin/clang-format -i
        language: system
        types_or: [c++]
