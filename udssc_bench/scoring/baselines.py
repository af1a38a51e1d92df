"""The reference submissions in ``baselines/submissions/``: real submission folders, scored like
any other entry (``udssc-bench score baselines/submissions/<name>``).

- ``idm``: α = 0 on every track (the policy file is a CNN with all-zero weights, a₊ = 0; at α = 0
  the correction does not enter the dynamics);
- ``es-seed``: the seed's method, OpenAI-ES on the seed's CNN at α = 0.7, one policy per track
  (Circle, Cross: the best of 3 trials of ``udssc-bench sweep --alphas 0.7 --trials 3``; the
  city tracks: one 20-iteration run with 4 shared-parameter agents), exported to ONNX.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from udssc_bench.atomic import atomic_write_text
from udssc_bench.export import export
from udssc_bench.nets import build_policy
from udssc_bench.scoring.protocol import TRACKS

HEADER = """name = "{name}"
authors = ["udssc-bench maintainers"]
contact = "see the repository"
description = "{description}"
licence = "MIT"
"""


def _toml(name: str, description: str, tracks: dict[str, tuple[float, str]]) -> str:
    text = HEADER.format(name=name, description=description)
    for env, (alpha, policy) in tracks.items():
        text += f'\n[tracks.{env}]\nalpha = {alpha}\npolicy = "{policy}"\n'
        if TRACKS[env].observation != "raster":
            text += f'observation = "{TRACKS[env].observation}"\n'
    return text


def write_idm(root: Path) -> Path:
    """The IDM entry: α = 0 on every track, with an all-zero network of the track's observation
    (the correction does not enter the dynamics at α = 0)."""
    from udssc_bench.nets import policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.runs import write_policy_file

    folder = root / "idm"
    folder.mkdir(parents=True, exist_ok=True)
    tracks = {}
    for tid, t in TRACKS.items():
        env_cfg = config_class(t.env_id).from_kwargs(**t.config)
        cfg = policy_config_for(env_cfg)  # the track's observation and action bounds
        stem = "zero" if t.observation == "raster" else f"zero-{t.observation}"
        write_policy_file(
            folder / f"{stem}.safetensors",
            np.zeros(build_policy(cfg).n_params, np.float32),
            {
                "policy_config": cfg.to_dict(),
                "env_config": {"alpha": 0.0, "observation": t.observation},
            },
        )
        tracks[tid] = (0.0, f"{stem}.safetensors")
    text = _toml("idm", "Plain IDM (alpha = 0): the baseline every entry is compared with.", tracks)
    atomic_write_text(folder / "submission.toml", text)
    return folder


ES_DESCRIPTION = (
    "OpenAI-ES on the seed's CNN (Salimans et al. 2017, as in the seed paper), alpha 0.7, best of "
    "3 trials by validation return: Circle 100 iterations per trial, Cross 50; the city tracks "
    "share one run of 20 iterations with 4 shared-parameter agents, trained on udssc-v0's seed "
    "reward; see baselines/es/."
)


def write_entry(
    root: Path, policies: dict[str, Path], name: str = "es-seed", description: str = ES_DESCRIPTION
) -> Path:
    """A submission folder of trained policy files (one per track, exported to ONNX; tracks of
    one scene and observation share a file)."""
    folder = root / name
    tracks = {}
    for track, path in policies.items():
        spec = TRACKS[track]
        stem = spec.env_id.split("-v")[0] + (
            "" if spec.observation == "raster" else f"-{spec.observation}"
        )
        export(path, folder, stem)
        alpha = json.loads(path.with_suffix(".json").read_text())["env_config"]["alpha"]
        tracks[track] = (alpha, f"{stem}.onnx")
    atomic_write_text(folder / "submission.toml", _toml(name, description, tracks))
    return folder
