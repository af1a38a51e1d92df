"""``udssc-bench export``: a trained policy as ONNX and safetensors, ready for a submission."""

from __future__ import annotations

import json
import shutil
import warnings
from pathlib import Path

import numpy as np
import torch

from udssc_bench.evaluation.policies import load_policy


def export(policy_file: Path, out_dir: Path, stem: str = "policy") -> dict[str, str]:
    """Write ``<stem>.onnx``, ``<stem>.safetensors`` and its JSON into ``out_dir``; the ONNX
    model is checked against the torch policy on random rasters."""
    import onnxruntime as ort

    policy, meta = load_policy(policy_file)
    out_dir.mkdir(parents=True, exist_ok=True)
    cfg = policy.cfg
    onnx_path = out_dir / f"{stem}.onnx"
    dtype = torch.uint8 if cfg.input_dtype == np.uint8 else torch.float32
    dummy = torch.zeros(1, *cfg.obs_shape, dtype=dtype)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript exporter's deprecation notice
        torch.onnx.export(
            policy,
            (dummy,),
            str(onnx_path),
            input_names=["obs"],
            output_names=["a_plus"],
            dynamo=False,
            dynamic_axes={"obs": {0: "batch"}, "a_plus": {0: "batch"}},
        )
    _stamp_origin(onnx_path, meta)
    st_path = out_dir / f"{stem}.safetensors"
    if policy_file.resolve() != st_path.resolve():
        shutil.copyfile(policy_file, st_path)
        st_path.with_suffix(".json").write_text(json.dumps(meta, indent=2) + "\n")
    x = np.random.default_rng(0).integers(0, 256, (4, *cfg.obs_shape)).astype(cfg.input_dtype)
    sess = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    got = sess.run(None, {"obs": x})[0]
    want = policy(torch.from_numpy(x)).detach().numpy()
    if not np.allclose(got, want, atol=1e-4):
        raise RuntimeError(f"exported ONNX differs from the policy by {np.abs(got - want).max()}")
    return {"onnx": str(onnx_path), "safetensors": str(st_path)}


def _stamp_origin(onnx_path: Path, meta: dict) -> None:
    """Record the env id, α, observation type and shape in the ONNX file's metadata."""
    import onnx

    from udssc_bench.evaluation.policy_files import origin_from_meta, origin_metadata

    model = onnx.load(str(onnx_path))
    for key, value in origin_metadata(origin_from_meta(meta)).items():
        entry = model.metadata_props.add()
        entry.key, entry.value = key, value
    onnx.save(model, str(onnx_path))
