"""Load a trained policy file safely: safetensors weights + JSON side-car, never pickle."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from udssc_bench.es.policy import CNNPolicy, PolicyConfig

REFUSED_SUFFIXES = (".pt", ".pth", ".pkl", ".pickle", ".ckpt", ".bin", ".joblib")


class PolicyFileError(ValueError):
    """A policy file is missing, of a refused format, or inconsistent with its metadata."""


def load_policy(path: str | Path) -> tuple[CNNPolicy, dict]:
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
    cfg = PolicyConfig(**meta.get("policy_config", {}))
    try:
        tensors = load_file(str(path))
    except Exception as exc:  # noqa: BLE001 - safetensors raises several types on bad input
        raise PolicyFileError(f"{path.name} is not a valid safetensors file: {exc}") from exc
    if "theta" not in tensors:
        raise PolicyFileError(f"{path.name} holds no 'theta' tensor (keys: {sorted(tensors)})")
    policy = CNNPolicy(cfg)
    try:
        policy.set_flat(tensors["theta"])
    except ValueError as exc:
        raise PolicyFileError(f"{path.name}: {exc} for its policy_config") from exc
    policy.eval()
    return policy, meta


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
        raise PolicyFileError(f"{path.name} is {size / 2**20:.0f} MiB; the limit is "
                              f"{MAX_POLICY_BYTES / 2**20:.0f} MiB")  # fmt: skip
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
                raise PolicyFileError(f"{path.name} refers to external data files; submit one "
                                      "self-contained .onnx file")  # fmt: skip
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = opts.inter_op_num_threads = 1
        try:
            self.session = ort.InferenceSession(model.SerializeToString(), opts,
                                                providers=["CPUExecutionProvider"])  # fmt: skip
        except Exception as exc:  # noqa: BLE001
            raise PolicyFileError(f"onnxruntime cannot run {path.name}: {exc}") from exc
        inputs = self.session.get_inputs()
        if len(inputs) != 1:
            raise PolicyFileError(f"{path.name} has {len(inputs)} inputs; expected one raster")
        self.input = inputs[0].name
        self.float_input = "float" in inputs[0].type

    def act(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        agents = list(obs)
        batch = np.stack([obs[a] for a in agents])
        if self.float_input:
            batch = batch.astype(np.float32)
        out = np.asarray(self.session.run(None, {self.input: batch})[0], dtype=np.float32)
        if out.size != len(agents):
            raise PolicyFileError(f"the model returned shape {out.shape} for {len(agents)} "
                                  "agents; expected one a₊ per agent")  # fmt: skip
        out = out.reshape(len(agents))
        return {a: out[k : k + 1] for k, a in enumerate(agents)}


def load_any_policy(path: str | Path):
    """A policy function {agent: raster} → {agent: a₊} from a .safetensors or .onnx file."""
    path = Path(path)
    check_file(path)
    if path.suffix.lower() == ".onnx":
        return OnnxPolicy(path).act
    return load_policy(path)[0].act
