"""Run folders, for every trainer alike: checkpoints and policy files (safetensors tensors + a
JSON side-car, never pickle), written atomically, and the resume that finds the last good one.

Every file is written atomically: a temporary file in the same folder, flushed to disk (fsync),
renamed over the target, the folder synced; a crash leaves the old file or the new one, never a
torn one. :func:`latest_good` verifies checkpoints newest first and falls back to the last good.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from safetensors.numpy import load_file, save_file

from udssc_bench.atomic import atomic_write_bytes, atomic_write_text

__all__ = [
    "CheckpointError",
    "atomic_write_bytes",
    "atomic_write_text",
    "latest_good",
    "load",
    "save",
]


def save(path: Path, tensors: dict[str, np.ndarray], meta: dict[str, Any]) -> None:
    """Write ``path`` (.safetensors) and its .json side-car, each atomically (side-car first,
    so a tensor file never exists without the metadata that describes it)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path.with_suffix(".json"), json.dumps(meta, indent=2) + "\n")
    arrays = {k: np.ascontiguousarray(v) for k, v in tensors.items()}
    atomic_write_bytes(path, lambda tmp: save_file(arrays, str(tmp)))


def load(path: Path) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """Read a checkpoint or policy file and its JSON side-car."""
    side = path.with_suffix(".json")
    meta = json.loads(side.read_text()) if side.exists() else {}
    return load_file(str(path)), meta


class CheckpointError(RuntimeError):
    """No usable checkpoint to resume from."""


def latest_good(
    folder: Path, keys: tuple[str, ...], n_params: int
) -> tuple[Path, dict[str, np.ndarray], list[tuple[Path, str]]] | None:
    """The newest checkpoint that reads back whole (every tensor of ``keys``, ``theta`` of
    ``n_params`` values), its tensors, and the newer ones that did not (path, reason); None when
    the folder holds no checkpoint at all."""
    found = sorted(folder.glob("iter_*.safetensors"), reverse=True)
    if not found:
        return None
    bad: list[tuple[Path, str]] = []
    for path in found:
        try:
            tensors = load_file(str(path))
            missing = [k for k in keys if k not in tensors]
            if missing:
                raise ValueError(f"lacks {', '.join(missing)}")
            if tensors["theta"].shape != (n_params,):
                raise ValueError(f"θ has shape {tensors['theta'].shape}, expected ({n_params},)")
            return path, tensors, bad
        except Exception as exc:  # noqa: BLE001 - safetensors raises several types on bad input
            bad.append((path, f"{type(exc).__name__}: {exc}"))
    names = "; ".join(f"{p.name} ({why.splitlines()[0][:120]})" for p, why in bad)
    raise CheckpointError(
        f"no checkpoint in {folder} reads back whole ({names}): nothing to resume from; move "
        f"the damaged files away and run again with --resume to start this run over, or "
        f"without --resume and another --out"
    )
