"""Policy files from strangers: what may be loaded, and ONNX models run by onnxruntime.

Nothing here imports torch: scoring an ONNX file needs onnxruntime only. Pickle-based formats
are refused before any byte is deserialised.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

REFUSED_SUFFIXES = (".pt", ".pth", ".pkl", ".pickle", ".ckpt", ".bin", ".joblib")


class PolicyFileError(ValueError):
    """A policy file is missing, of a refused format, or inconsistent with its metadata."""


MAX_POLICY_BYTES = 64 * 1024 * 1024
_PICKLE_MAGIC = (b"\x80", b"PK\x03\x04")  # pickle protocol ≥ 2, zip (torch.save)


def check_file(path: Path) -> None:
    """Refuse what must not be loaded: pickles (by name or by magic bytes), links, huge files."""
    if path.is_symlink():
        raise PolicyFileError(f"{path.name} is a symbolic link; submit the file itself")
    if path.suffix.lower() in REFUSED_SUFFIXES:
        raise PolicyFileError(
            f"{path.name}: pickle-based files are refused (they can run code when loaded); "
            "export the weights as .safetensors or .onnx"
        )
    if path.suffix.lower() not in (".safetensors", ".onnx"):
        raise PolicyFileError(f"{path.name}: unknown policy format; use .onnx or .safetensors")
    if not path.is_file():
        raise PolicyFileError(f"no policy file at {path}")
    size = path.stat().st_size
    if size > MAX_POLICY_BYTES:
        raise PolicyFileError(
            f"{path.name} is {size / 2**20:.0f} MiB; the limit is "
            f"{MAX_POLICY_BYTES / 2**20:.0f} MiB"
        )
    with path.open("rb") as f:
        head = f.read(4)
    if path.suffix.lower() == ".safetensors" and head.startswith(_PICKLE_MAGIC):
        raise PolicyFileError(f"{path.name} looks like a pickle or zip archive, not safetensors")


class OnnxPolicy:
    """An ONNX model run by onnxruntime on one CPU thread: uint8 (B, S, S, F) → a₊ (B,)."""

    def __init__(self, path: Path) -> None:
        import onnx
        import onnxruntime as ort

        try:
            model = onnx.load(str(path), load_external_data=False)
        except Exception as exc:  # noqa: BLE001 - protobuf errors vary
            raise PolicyFileError(f"{path.name} is not a valid ONNX model: {exc}") from exc
        for t in model.graph.initializer:
            if t.data_location == onnx.TensorProto.EXTERNAL:
                raise PolicyFileError(
                    f"{path.name} refers to external data files; submit one "
                    "self-contained .onnx file"
                )
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = opts.inter_op_num_threads = 1
        opts.log_severity_level = 4  # failures reach the caller as exceptions, not as log spam
        try:
            self.session = ort.InferenceSession(
                model.SerializeToString(), opts, providers=["CPUExecutionProvider"]
            )
        except Exception as exc:  # noqa: BLE001
            raise PolicyFileError(f"onnxruntime cannot run {path.name}: {exc}") from exc
        inputs = self.session.get_inputs()
        if len(inputs) != 1:
            raise PolicyFileError(f"{path.name} has {len(inputs)} inputs; expected one raster")
        self.input = inputs[0].name
        self.float_input = "float" in inputs[0].type

    def run(self, batch: np.ndarray) -> np.ndarray:
        """The model's raw output for a batch of observations (B, S, S, F) uint8, as float32."""
        if self.float_input:
            batch = batch.astype(np.float32)
        return np.asarray(self.session.run(None, {self.input: batch})[0], dtype=np.float32)

    def act(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        agents = list(obs)
        out = self.run(np.stack([obs[a] for a in agents]))
        if out.size != len(agents):
            raise PolicyFileError(
                f"the model returned shape {out.shape} for {len(agents)} "
                "agents; expected one a₊ per agent"
            )
        out = out.reshape(len(agents))
        return {a: out[k : k + 1] for k, a in enumerate(agents)}


ORIGIN_KEYS = ("env_id", "alpha", "observation", "obs_shape")
"""What a policy file records of where it was trained (safetensors side-car, ONNX metadata)."""


def origin_from_meta(meta: dict) -> dict:
    """The origin (``ORIGIN_KEYS``) of a trained policy's JSON side-car; missing keys omitted."""
    env_cfg = meta.get("env_config", {})
    out: dict = {k: env_cfg[k] for k in ("alpha", "observation") if k in env_cfg}
    if env_cfg and "observation" not in out:
        out["observation"] = "raster"  # files written before observation types existed
    env_id = meta.get("env_id") or meta.get("train_config", {}).get("env")
    if env_id:
        out["env_id"] = env_id
    pol = meta.get("policy_config")
    if pol:
        if "obs_shape" in pol:
            out["obs_shape"] = tuple(pol["obs_shape"])
        elif "obs_size_px" in pol:
            out["obs_shape"] = (pol["obs_size_px"], pol["obs_size_px"], pol.get("obs_frames", 5))
    return out


def onnx_origin(path: Path) -> dict:
    """The origin an ONNX file declares in its ``udssc_bench.*`` metadata (empty if none)."""
    import onnx

    model = onnx.load(str(path), load_external_data=False)
    props = {
        p.key.removeprefix("udssc_bench."): p.value
        for p in model.metadata_props
        if p.key.startswith("udssc_bench.")
    }
    out: dict = {k: props[k] for k in ("env_id", "observation") if k in props}
    if "alpha" in props:
        out["alpha"] = float(props["alpha"])
    if "obs_shape" in props:
        out["obs_shape"] = tuple(int(x) for x in props["obs_shape"].split("x"))
    return out


def file_origin(path: Path) -> dict:
    """The origin a policy file records: an ONNX file's metadata, or the JSON side-car of a
    .safetensors file (read as JSON only; empty when there is none or it is not a JSON object)."""
    if path.suffix.lower() == ".onnx":
        return onnx_origin(path)
    side = path.with_suffix(".json")
    if side.is_symlink() or not side.is_file() or side.stat().st_size > 1024 * 1024:
        return {}
    try:
        meta = json.loads(side.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        return {}
    return origin_from_meta(meta) if isinstance(meta, dict) else {}


def onnx_input_shape(path: Path) -> tuple[int | None, ...]:
    """The declared shape of an ONNX model's input, batch dimension dropped (None: symbolic)."""
    import onnx

    model = onnx.load(str(path), load_external_data=False)
    dims = model.graph.input[0].type.tensor_type.shape.dim
    return tuple(d.dim_value if d.HasField("dim_value") else None for d in dims[1:])


def origin_metadata(origin: dict) -> dict[str, str]:
    """The ONNX metadata entries (key → text) that record an origin."""
    out = {f"udssc_bench.{k}": str(v) for k, v in origin.items() if k != "obs_shape"}
    if "obs_shape" in origin:
        out["udssc_bench.obs_shape"] = "x".join(str(x) for x in origin["obs_shape"])
    return out


def check_origin(origin: dict, env_id: str, shape: tuple[int, ...], observation: str) -> str | None:
    """Refuse a policy whose observation shape differs from the env's (:class:`PolicyFileError`);
    a warning (or None) when it was trained on another scene or observation type."""
    have = origin.get("obs_shape")
    if have is not None and tuple(have) != tuple(shape):
        raise PolicyFileError(
            f"the policy expects observations of shape {tuple(have)} "
            f"({origin.get('observation', 'raster')}); {env_id} gives {tuple(shape)} "
            f"({observation}): set --observation and the obs_* flags as in training"
        )
    notes = []
    trained = origin.get("env_id")
    if trained and trained != env_id:
        notes.append(
            f"the policy was trained on {trained} (α = {origin.get('alpha')}); it now "
            f"runs on {env_id}"
        )
    seen = origin.get("observation")
    if seen and seen != observation:
        notes.append(f"it was trained on {seen} observations, the env gives {observation}")
    return "; ".join(notes) or None
