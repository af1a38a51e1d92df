"""Checkpoints and policy files: safetensors tensors + a JSON side-car (never pickle)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from safetensors.numpy import load_file, save_file


def save(path: Path, tensors: dict[str, np.ndarray], meta: dict[str, Any]) -> None:
    """Write ``path`` (.safetensors) and ``path`` with suffix .json, atomically each."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    save_file({k: np.ascontiguousarray(v) for k, v in tensors.items()}, str(tmp))
    tmp.replace(path)
    side = path.with_suffix(".json")
    tmp_json = side.with_suffix(".json.tmp")
    tmp_json.write_text(json.dumps(meta, indent=2) + "\n")
    tmp_json.replace(side)


def load(path: Path) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """Read a checkpoint or policy file and its JSON side-car."""
    side = path.with_suffix(".json")
    meta = json.loads(side.read_text()) if side.exists() else {}
    return load_file(str(path)), meta


def latest(folder: Path) -> Path | None:
    """The newest ``iter_*.safetensors`` in ``folder``, or None."""
    found = sorted(folder.glob("iter_*.safetensors"))
    return found[-1] if found else None
