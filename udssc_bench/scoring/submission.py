"""Leaderboard submissions: a folder with ``submission.toml`` and one policy file per track.

```toml
name = "my-controller"
authors = ["A. Author"]
contact = "a@example.org"
description = "What it is, how it was trained."
licence = "MIT"

[tracks.circle-v0]
alpha = 0.7
policy = "circle.onnx"          # .onnx (any architecture) or .safetensors (the built-in CNN)

[tracks.cross-v0]
alpha = 0.7
policy = "cross.safetensors"
```

Submissions are untrusted: nothing in them is imported, executed or unpickled. Pickle-based
files and unknown formats are refused by name and magic bytes before any byte is deserialised;
policy paths must stay inside the folder; sizes are capped.
"""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from udssc_bench.evaluation.policy_files import PolicyFileError, check_file

REQUIRED = ("name", "authors", "contact", "description", "licence")
MAX_TOML_BYTES = 64 * 1024


def _check_input(path: Path, shape: tuple[int, ...]) -> None:
    from udssc_bench.evaluation.policy_files import onnx_input_shape

    try:
        have = onnx_input_shape(path)
    except Exception as exc:  # noqa: BLE001 - a malformed protobuf
        raise PolicyFileError(f"{path.name} is not a valid ONNX model: {exc}") from exc
    if len(have) != len(shape) or any(
        h is not None and h != w for h, w in zip(have, shape, strict=True)
    ):
        raise PolicyFileError(f"{path.name} takes inputs of shape (batch, "
                              f"{', '.join('?' if h is None else str(h) for h in have)}); the "
                              f"track gives (batch, {', '.join(map(str, shape))})")  # fmt: skip


class SubmissionError(ValueError):
    """A submission folder is malformed; the message names the problem and the fix."""


@dataclass(frozen=True)
class Track:
    env_id: str
    alpha: float
    policy: Path


@dataclass(frozen=True)
class Submission:
    folder: Path
    name: str
    authors: tuple[str, ...]
    contact: str
    description: str
    licence: str
    tracks: dict[str, Track] = field(default_factory=dict)

    def hashes(self) -> dict[str, str]:
        """sha256 of submission.toml and every policy file."""
        files = [self.folder / "submission.toml", *(t.policy for t in self.tracks.values())]
        return {f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in files}

    def meta(self) -> dict:
        return {"name": self.name, "authors": list(self.authors), "contact": self.contact,
                "description": self.description, "licence": self.licence,
                "folder": str(self.folder), "files_sha256": self.hashes()}  # fmt: skip


def load_submission(
    folder: str | Path,
    known_envs: tuple[str, ...],
    known_observations: dict[str, tuple[str, tuple[int, ...]]] | None = None,
) -> Submission:
    """Parse and validate a submission folder (no policy is run here; an ONNX file's declared
    input is read). ``known_observations``: each track's observation type and shape; a track
    whose ``observation`` or ONNX input differs is refused."""
    folder = Path(folder)
    toml_path = folder / "submission.toml"
    if not toml_path.is_file():
        raise SubmissionError(f"{folder} has no submission.toml (see leaderboard/README.md)")
    if toml_path.stat().st_size > MAX_TOML_BYTES:
        raise SubmissionError("submission.toml is larger than 64 KiB")
    try:
        data = tomllib.loads(toml_path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SubmissionError(f"submission.toml is not valid TOML: {exc}") from exc
    missing = [k for k in REQUIRED if not data.get(k)]
    if missing:
        raise SubmissionError(f"submission.toml lacks {', '.join(missing)}")
    authors = data["authors"]
    if not isinstance(authors, list) or not all(isinstance(a, str) for a in authors):
        raise SubmissionError("authors must be a list of names")
    tracks_raw = data.get("tracks")
    if not isinstance(tracks_raw, dict) or not tracks_raw:
        raise SubmissionError(f"submission.toml names no [tracks.<env>]; tracks: {known_envs}")
    tracks = {}
    root = folder.resolve()
    for env_id, spec in tracks_raw.items():
        if env_id not in known_envs:
            from udssc_bench.scoring.protocol import RENAMED

            hint = (f": protocol-v1's city track is scored as {RENAMED[env_id]!r} now; rename "
                    f"[tracks.{env_id}]" if env_id in RENAMED else "")  # fmt: skip
            raise SubmissionError(
                f"unknown track {env_id!r}; protocol tracks: {', '.join(known_envs)}{hint}"
            )
        if not isinstance(spec, dict) or "policy" not in spec or "alpha" not in spec:
            raise SubmissionError(f"[tracks.{env_id}] needs alpha and policy")
        want = known_observations.get(env_id) if known_observations else None
        declared = spec.get("observation", want[0] if want else "raster")  # default: the track's
        if want is not None and declared != want[0]:
            raise SubmissionError(
                f"[tracks.{env_id}] declares observation = {declared!r}, but the track is scored "
                f"on {want[0]!r} observations of shape {want[1]}"
            )
        alpha = spec["alpha"]
        if not isinstance(alpha, int | float) or not 0.0 <= float(alpha) <= 1.0:
            raise SubmissionError(f"[tracks.{env_id}] alpha={alpha!r} must be a number in [0, 1]")
        policy = folder / str(spec["policy"])
        if policy.is_symlink():
            raise SubmissionError(f"[tracks.{env_id}] {policy.name} is a symbolic link; "
                                  "submit the file itself")  # fmt: skip
        if root not in policy.resolve().parents:
            raise SubmissionError(f"[tracks.{env_id}] policy {spec['policy']!r} leaves the folder")
        try:
            check_file(policy)
            if want is not None and policy.suffix.lower() == ".onnx":
                _check_input(policy, want[1])
        except PolicyFileError as exc:
            raise SubmissionError(f"[tracks.{env_id}] {exc}") from exc
        tracks[env_id] = Track(env_id, float(alpha), policy)
    return Submission(folder, str(data["name"]), tuple(authors), str(data["contact"]),
                      str(data["description"]), str(data["licence"]), tracks)  # fmt: skip
