"""Run folders, for every trainer alike (ES and PPO are peers here): the resume guard, the
config metadata, the metrics, checkpoints with the trainer's own keys and policy files
(safetensors tensors + a JSON side-car, never pickle), and the resume that finds the last good
checkpoint. :class:`RunFolder` is one run's folder; :func:`write_policy_file` is the one writer
of a policy file (the trainers' and the leaderboard's baselines alike).

A run folder holds ``config.json`` (:func:`run_metadata`), ``metrics.jsonl`` (a line per
iteration), ``checkpoints/iter_NNNNN.safetensors`` and, at the end, ``policy.safetensors`` with
``policy.json``.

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
    "RunFolder",
    "atomic_write_bytes",
    "atomic_write_text",
    "latest_good",
    "load",
    "run_metadata",
    "save",
    "write_policy_file",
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


def write_policy_file(path: Path, theta: np.ndarray, meta: dict[str, Any]) -> None:
    """A policy file: θ (d,) float32 as ``theta`` in ``path`` (.safetensors), and ``meta`` (at
    least ``policy_config``, the network θ belongs to) in its .json side-car, atomically."""
    if "policy_config" not in meta:
        raise ValueError("a policy file's metadata needs its policy_config")
    save(path, {"theta": np.asarray(theta, dtype=np.float32)}, meta)


def init_theta(path: Path, pol_cfg) -> np.ndarray:
    """θ (d,) float32 of a policy file (``--init-policy``) for a run whose network is ``pol_cfg``:
    the same network, or an error that says which part differs. ES starts its search there, PPO
    its actor."""
    from udssc_bench.evaluation.policies import PolicyFileError, load_policy

    policy, _ = load_policy(path)
    theirs, mine = policy.cfg.to_dict(), pol_cfg.to_dict()
    differ = sorted(k for k in mine if theirs[k] != mine[k])
    if differ:
        raise PolicyFileError(
            f"--init-policy {path}: its network differs from this run's in {', '.join(differ)} "
            f"({theirs[differ[0]]!r} against {mine[differ[0]]!r}); start from a policy "
            "trained on the same env and observation type"
        )
    return np.asarray(policy.get_flat(), dtype=np.float32).copy()


def run_metadata(
    train_config: dict[str, Any], env_id: str, env_config, policy_config, **extra: Any
) -> dict[str, Any]:
    """``config.json`` of a run: what was asked for (``train_config``), the env's full config, the
    network, the trainer's own entries (``extra``) and the provenance (package version, git
    commit, SUMO and Python versions)."""
    from udssc_bench.provenance import provenance

    return {
        "train_config": train_config,
        **extra,
        "env_config": env_config.to_dict(),
        "env_id": env_id,
        "policy_config": policy_config.to_dict(),
        **provenance(),
    }


class RunFolder:
    """One training run's folder (see the module docstring)."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.checkpoints = self.path / "checkpoints"

    def claim(self, resume: bool) -> None:
        """Refuse to train over another run unless resuming it (raises FileExistsError)."""
        if self.path.exists() and any(self.path.iterdir()) and not resume:
            raise FileExistsError(f"{self.path} already holds a run: pass --resume, or a new --out")
        self.path.mkdir(parents=True, exist_ok=True)

    def write_config(self, meta: dict[str, Any]) -> None:
        atomic_write_text(self.path / "config.json", json.dumps(meta, indent=2) + "\n")

    def write_verdict(self, verdict: dict[str, Any]) -> None:
        """``verdict.json`` (:mod:`udssc_bench.evaluation.verdict`), atomically."""
        atomic_write_text(self.path / "verdict.json", json.dumps(verdict, indent=2) + "\n")

    def read_metrics(self) -> list[dict[str, Any]]:
        """The rows of ``metrics.jsonl`` (none when there is no file yet)."""
        path = self.path / "metrics.jsonl"
        lines = path.read_text().splitlines() if path.exists() else []
        return [json.loads(x) for x in lines]

    def write_metrics(self, rows: list[dict[str, Any]]) -> None:
        """``metrics.jsonl``, a JSON line per row, rewritten atomically."""
        text = "".join(json.dumps(m) + "\n" for m in rows)
        atomic_write_text(self.path / "metrics.jsonl", text)

    def checkpoint(self, iteration: int, tensors: dict[str, np.ndarray], meta: dict) -> Path:
        """Write the trainer's tensors (its own keys; ``theta`` among them) for ``iteration``."""
        path = self.checkpoints / f"iter_{iteration:05d}.safetensors"
        save(path, tensors, {**meta, "iteration": iteration})
        return path

    def latest(self, keys: tuple[str, ...], n_params: int):
        """:func:`latest_good` of this run's checkpoints."""
        return latest_good(self.checkpoints, keys, n_params)

    def write_policy(self, theta: np.ndarray, meta: dict[str, Any]) -> Path:
        """The run's final ``policy.safetensors`` (θ and ``meta``, e.g. its evaluation)."""
        path = self.path / "policy.safetensors"
        write_policy_file(path, theta, meta)
        return path
