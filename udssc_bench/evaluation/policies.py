"""Open a policy file safely, for the CLI and the workers alike: safetensors weights + JSON
side-car (never pickle), or ONNX in onnxruntime (sandboxed for other people's files)."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from udssc_bench.evaluation.policy_files import OnnxPolicy, PolicyFileError, check_file
from udssc_bench.nets import FlatPolicy, PolicyConfig, build_policy

__all__ = ["OnnxPolicy", "PolicyFileError", "check_file", "load_policy", "open_policy_file"]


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


def open_policy_file(
    path: str | Path, sandbox: tuple[int, float] | None = None
) -> tuple[Callable, dict, Callable[[], None] | None]:
    """A policy file, as the CLI and the scoring workers both open it: (act, origin, close).

    ``.onnx`` (any architecture) runs in onnxruntime: in this process, or with ``sandbox`` =
    (memory cap [MiB], per-decision timeout [s]) in a capped, watched process of its own
    (:mod:`udssc_bench.evaluation.sandbox`; for other people's files); ``.safetensors`` is the
    built-in network (in this process: its weights are data, never code).

    ``origin``: what the file says it was trained on (:func:`~udssc_bench.evaluation.policy_files.
    check_origin` compares it with a track; empty for a sandboxed file, whose bytes are parsed
    only inside the sandbox); ``close``: what frees the sandbox (None: nothing to free).
    """
    from udssc_bench.evaluation.policy_files import onnx_origin, origin_from_meta

    path = Path(path)
    if path.suffix.lower() == ".onnx":
        check_file(path)
        if sandbox is None:
            return OnnxPolicy(path).act, onnx_origin(path), None
        from udssc_bench.evaluation.sandbox import SandboxedOnnx

        boxed = SandboxedOnnx(path, *sandbox)
        return boxed, {}, boxed.close
    policy, meta = load_policy(path)
    origin = origin_from_meta(meta)
    origin.setdefault("obs_shape", policy.cfg.obs_shape)
    return policy.act, origin, None
