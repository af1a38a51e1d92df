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
shield = "ttc"                  # optional: none (default), gipps, ttc (protocol.PROTOCOL_SHIELDS)
```

A declared shield is played by the project's own implementation (the env's ``shield=``), never
by anything in the submission.

Submissions are untrusted: nothing in them is imported, executed or unpickled. Pickle-based
files and unknown formats are refused by name and magic bytes before any byte is deserialised;
policy paths must stay inside the folder; sizes are capped.
"""

from __future__ import annotations

import hashlib
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from udssc_bench.evaluation.policy_files import PolicyFileError, check_file, file_origin
from udssc_bench.scoring.fields import (
    MAX_FOLDER_ENTRIES,
    POLICY_PATH_LIMIT,
    TOP_KEYS,
    TRACK_KEYS,
    FieldError,
    check_keys,
    check_metadata,
    check_number,
    check_text,
)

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
        raise PolicyFileError(
            f"{path.name} takes inputs of shape (batch, "
            f"{', '.join('?' if h is None else str(h) for h in have)}); the "
            f"track gives (batch, {', '.join(map(str, shape))})"
        )


def _shield(spec: dict, env_id: str) -> str:
    """The track's declared shield, checked against the protocol's shields."""
    from udssc_bench.scoring.protocol import PROTOCOL_ID, PROTOCOL_SHIELDS
    from udssc_bench.shields import SHIELDS

    name = check_text(spec.get("shield", "none"), f"[tracks.{env_id}] shield", 32)
    if name not in PROTOCOL_SHIELDS:
        newer = f" ({name!r} is the envs' but not yet scored under {PROTOCOL_ID})"
        raise FieldError(
            f"[tracks.{env_id}] shield = {name!r}: choose one of {', '.join(PROTOCOL_SHIELDS)}"
            + (newer if name in SHIELDS else "")
        )
    return name


class SubmissionError(ValueError):
    """A submission folder is malformed; the message names the problem and the fix."""


@dataclass(frozen=True)
class Track:
    env_id: str
    alpha: float
    policy: Path
    shield: str = "none"
    """the shield scoring plays this track behind (:data:`~udssc_bench.scoring.protocol.
    PROTOCOL_SHIELDS`)"""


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
        return {
            "name": self.name,
            "authors": list(self.authors),
            "contact": self.contact,
            "description": self.description,
            "licence": self.licence,
            "folder": str(self.folder),
            "files_sha256": self.hashes(),
        }


def _count_entries(folder: Path) -> None:
    """Refuse a folder with more than :data:`MAX_FOLDER_ENTRIES` entries (counted lazily)."""
    with os.scandir(folder) as it:
        for n, _ in enumerate(it, 1):
            if n > MAX_FOLDER_ENTRIES:
                raise SubmissionError(
                    f"{folder} holds more than {MAX_FOLDER_ENTRIES} files: a submission is "
                    "submission.toml and its policy files"
                )


def load_submission(
    folder: str | Path,
    known_envs: tuple[str, ...],
    known_observations: dict[str, tuple[str, tuple[int, ...]]] | None = None,
    allow_reserved: bool = False,
) -> Submission:
    """Parse and validate a submission folder before anything is scored: every field of
    ``submission.toml`` (:mod:`udssc_bench.scoring.fields`), the tracks, the policy files (no
    policy is run here; an ONNX file's declared input is read). ``known_observations``: each
    track's observation type and shape; a track whose ``observation`` or ONNX input differs is
    refused. ``allow_reserved``: the operator scores one of the project's own baseline rows."""
    folder = Path(folder)
    toml_path = folder / "submission.toml"
    if not folder.is_dir() or not toml_path.is_file() or toml_path.is_symlink():
        raise SubmissionError(f"{folder} has no submission.toml (see leaderboard/README.md)")
    _count_entries(folder)
    if toml_path.stat().st_size > MAX_TOML_BYTES:
        raise SubmissionError("submission.toml is larger than 64 KiB")
    try:
        data = tomllib.loads(toml_path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SubmissionError(f"submission.toml is not valid TOML: {exc}") from exc
    try:
        check_keys(data, TOP_KEYS, "submission.toml")
        meta = check_metadata(data, allow_reserved)
        tracks = _tracks(folder, data.get("tracks"), known_envs, known_observations)
    except FieldError as exc:
        raise SubmissionError(f"submission.toml: {exc}") from None
    return Submission(
        folder,
        meta["name"],
        tuple(meta["authors"]),
        meta["contact"],
        meta["description"],
        meta["licence"],
        tracks,
    )


def _tracks(
    folder: Path, tracks_raw, known_envs: tuple[str, ...], known_observations: dict | None
) -> dict[str, Track]:
    if not isinstance(tracks_raw, dict) or not tracks_raw:
        raise FieldError(f"names no [tracks.<env>]; tracks: {', '.join(known_envs)}")
    tracks = {}
    root = folder.resolve()
    for env_id, spec in tracks_raw.items():
        if env_id not in known_envs:
            from udssc_bench.scoring.protocol import RENAMED

            hint = (
                f": protocol-v1's city track is scored as {RENAMED[env_id]!r} now; rename "
                f"[tracks.{env_id}]"
                if env_id in RENAMED
                else ""
            )
            raise FieldError(
                f"unknown track {env_id[:64]!r}; protocol tracks: {', '.join(known_envs)}{hint}"
            )
        if not isinstance(spec, dict) or "policy" not in spec:
            raise FieldError(
                f"[tracks.{env_id}] needs a policy (and alpha, unless the file records it)"
            )
        check_keys(spec, TRACK_KEYS, f"[tracks.{env_id}]")
        name = check_text(spec["policy"], f"[tracks.{env_id}] policy", POLICY_PATH_LIMIT)
        policy = folder / name
        if policy.is_symlink():
            raise FieldError(
                f"[tracks.{env_id}] {policy.name} is a symbolic link; submit the file itself"
            )
        if root not in policy.resolve().parents:
            raise FieldError(f"[tracks.{env_id}] policy {name!r} leaves the folder")
        try:
            check_file(policy)
            origin = file_origin(policy)  # what the file records: α, observation type
        except Exception as exc:  # noqa: BLE001 - a malformed file is named, not raised
            raise FieldError(f"[tracks.{env_id}] {exc}") from None
        want = known_observations.get(env_id) if known_observations else None
        # default: what the file records, else the track's own
        declared = spec.get("observation", origin.get("observation", want[0] if want else "raster"))
        check_text(declared, f"[tracks.{env_id}] observation", 32)
        if want is not None and declared != want[0]:
            raise FieldError(
                f"[tracks.{env_id}] takes observation = {declared!r} (declared, or recorded in the "
                f"file), but the track is scored "
                f"on {want[0]!r} observations of shape {want[1]}"
            )
        if "alpha" not in spec and "alpha" not in origin:
            raise FieldError(f"[tracks.{env_id}] needs alpha: {name} records no training α")
        alpha = check_number(
            spec.get("alpha", origin.get("alpha")), f"[tracks.{env_id}] alpha", 0.0, 1.0
        )
        try:
            if want is not None and policy.suffix.lower() == ".onnx":
                _check_input(policy, want[1])
        except PolicyFileError as exc:
            raise FieldError(f"[tracks.{env_id}] {exc}") from exc
        tracks[env_id] = Track(env_id, alpha, policy, _shield(spec, env_id))
    return tracks
