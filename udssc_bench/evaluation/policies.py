"""Load a trained policy file safely: safetensors weights + JSON side-car, never pickle."""

from __future__ import annotations

import json
from pathlib import Path

from udssc_bench.evaluation.policy_files import OnnxPolicy, PolicyFileError, check_file
from udssc_bench.nets import FlatPolicy, PolicyConfig, build_policy

__all__ = ["OnnxPolicy", "PolicyFileError", "check_file", "load_policy"]


def load_policy(path: str | Path) -> tuple[FlatPolicy, dict]:
    """The CNN policy in ``path`` (.safetensors with a .json side-car) and its metadata.

    Pickle-based formats are refused before any byte is read: they can execute code.
    """
    path = Path(path)
    check_file(path)
    if path.suffix.lower() != ".safetensors":
        raise PolicyFileError(f"{path.name}: expected a .safetensors file of the built-in CNN")
    from safetensors.numpy import load_file

    side = path.with_suffix(".json")
    meta = json.loads(side.read_text()) if side.is_file() else {}
    cfg = PolicyConfig.from_dict(meta.get("policy_config", {}))
    try:
        tensors = load_file(str(path))
    except Exception as exc:  # noqa: BLE001 - safetensors raises several types on bad input
        raise PolicyFileError(f"{path.name} is not a valid safetensors file: {exc}") from exc
    if "theta" not in tensors:
        raise PolicyFileError(f"{path.name} holds no 'theta' tensor (keys: {sorted(tensors)})")
    policy = build_policy(cfg)
    try:
        policy.set_flat(tensors["theta"])
    except ValueError as exc:
        raise PolicyFileError(f"{path.name}: {exc} for its policy_config") from exc
    policy.eval()
    return policy, meta
