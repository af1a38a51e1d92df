"""The reference submissions in ``baselines/submissions/``: real submission folders, scored like
any other entry (``udssc-bench score baselines/submissions/<name>``).

- ``idm``: α = 0 on every track (the policy file is a CNN with all-zero weights, a₊ = 0; at α = 0
  the correction does not enter the dynamics);
- ``es-seed``: the seed's method, OpenAI-ES on the seed's CNN at α = 0.7, one policy per loop
  track (the best of 3 trials of ``udssc-bench sweep --alphas 0.7 --trials 3``), exported to
  ONNX (its udssc-v1 policy is in protocol-v3's archive);
- ``es-city``: ES with shared parameters on the udssc-v2 tracks (:data:`ES_CITY_DESCRIPTION`);
- ``es-randomized`` and ``ppo-state``: see ``baselines/README.md``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from udssc_bench.atomic import atomic_write_text
from udssc_bench.export import export
from udssc_bench.nets import build_policy
from udssc_bench.scoring.protocol import PROTOCOL_V5_TRACKS, TRACKS

HEADER = """name = "{name}"
authors = ["udssc-bench maintainers"]
contact = "see the repository"
description = "{description}"
licence = "MIT"
"""


def _toml(
    name: str, description: str, tracks: dict[str, tuple[float, str]], shield: str = "none"
) -> str:
    text = HEADER.format(name=name, description=description)
    for env, (alpha, policy) in tracks.items():
        text += f'\n[tracks.{env}]\nalpha = {alpha}\npolicy = "{policy}"\n'
        if TRACKS[env].observation != "raster":
            text += f'observation = "{TRACKS[env].observation}"\n'
        if shield != "none":
            text += f'shield = "{shield}"\n'
    return text


def _zero_stem(observation: str) -> str:
    return "zero" if observation == "raster" else f"zero-{observation}"


def write_idm(root: Path) -> Path:
    """The IDM entry: α = 0 on every track, with an all-zero network of the track's observation
    (the correction does not enter the dynamics at α = 0). One file per observation type, as
    protocol-v5's tracks wrote it (the last of them with that observation sets the file's input
    normaliser, which at zero weights and α = 0 changes nothing); the tracks added since reuse
    it, so its hash, and the results carried with it, stand."""
    from udssc_bench.nets import policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.runs import write_policy_file

    folder = root / "idm"
    folder.mkdir(parents=True, exist_ok=True)
    last = {t.observation: t for t in PROTOCOL_V5_TRACKS}  # the last track of each observation
    for t in last.values():
        env_cfg = config_class(t.env_id).from_kwargs(**t.config)
        cfg = policy_config_for(env_cfg)  # the track's observation and action bounds
        write_policy_file(
            folder / f"{_zero_stem(t.observation)}.safetensors",
            np.zeros(build_policy(cfg).n_params, np.float32),
            {
                "policy_config": cfg.to_dict(),
                "env_config": {"alpha": 0.0, "observation": t.observation},
            },
        )
    tracks = {tid: (0.0, f"{_zero_stem(t.observation)}.safetensors") for tid, t in TRACKS.items()}
    text = _toml("idm", "Plain IDM (alpha = 0): the baseline every entry is compared with.", tracks)
    atomic_write_text(folder / "submission.toml", text)
    return folder


ES_DESCRIPTION = (
    "OpenAI-ES on the seed's CNN (Salimans et al. 2017, as in the seed paper), alpha 0.7, best of "
    "3 trials by validation return: Circle 100 iterations per trial, Cross 50; see baselines/es/."
)

ES_CITY_DESCRIPTION = (
    "OpenAI-ES with one policy shared by the city's agents, alpha 0.3, on udssc-v2. 4 agents: "
    "the trainer's network first fitted to FollowerStopper's corrections (U = 6 m/s, a decision "
    "a second, 8 training seeds; baselines/imitation/fs_clone.py), then ES: on the state vector "
    "30 iterations and 20 more with conflicts priced at 100, on rasters 20 iterations. "
    "The high share (30 agents): the state vector from a fresh network, 100 iterations, then "
    "fine-tuned 30 iterations at a conflict price of 100 and 40 at 400. See baselines/es/."
)

PPO_DESCRIPTION = (
    "Shared-parameter PPO on TorchRL (independent actor and critic on each agent's own state "
    "vector), one trial per track from a fresh network, the last iterate kept. Circle and Cross: "
    "alpha 0.7, 6 minutes of wall time on 2 cores; of two seeds per scene the one the "
    "validation seeds pick (Circle seed 1, Cross seed 0). The city (udssc-v2), alpha 0.3, "
    "seed 0: 4 agents 18 minutes (79 iterations), the high share (30 agents) 25 minutes "
    "(22 iterations). See baselines/ppo/."
)

PPO_CLONE_DESCRIPTION = (
    "Shared-parameter PPO on TorchRL (as ppo-state) on udssc-v2's state vector, alpha 0.3, "
    "seed 0, its actor started from a behaviour clone of FollowerStopper (U = 6 m/s, a decision "
    "a second, 8 training seeds; baselines/imitation/fs_clone.py; the critic from a fresh "
    "network), 15 minutes of wall time on 2 cores per track: 20 iterations with 4 agents, 14 "
    "at the high share; the last iterate kept. See baselines/ppo/."
)

PPO_ES_DESCRIPTION = (
    "Shared-parameter PPO on TorchRL (as ppo-state) on udssc-v2's state vector, alpha 0.3, its "
    "actor started from es-city's policy of the same track (the critic from a fresh network), "
    "the last iterate kept. 4 agents: seed 3, conflicts priced at 100 in training, 25 minutes "
    "beside another run (31 iterations). The high share (30 of 60): seed 2, conflicts priced "
    "at 400, 25 minutes beside another run (13 iterations). See baselines/ppo/."
)

DAGGER_ES_DESCRIPTION = (
    "The trainer's raster CNN taught by es-city's 4-agent state-vector policy (DAgger, Ross et "
    "al. 2011): udssc-v2, 4 agents, alpha 0.3. A first fit from es-city's raster policy: the "
    "teacher drove 3 training episodes, then 3 rounds of 3 in which the student drove (the "
    "teacher on half, a quarter, an eighth of the decisions) and the teacher labelled every "
    "raster; mean squared error on its corrections, 1000 Adam steps of 64 per round and 4000 at "
    "the end. Then the same rounds again from that student, 1500 Adam steps of 128 per round and "
    "6000 at the end. Then a cautious fit from that student: the teacher drove 3 training "
    "episodes, then 2 rounds of 3 (the teacher on half and a quarter of the decisions), with "
    "the squared errors where the student accelerates more than its teacher weighted 6, 1000 "
    "Adam steps of 64 per round and 3000 at the end. Then the same rounds once more from that "
    "student, every episode under sensor, actuation and human faults drawn as train "
    "--randomize all draws them, the teacher labelling from the true state. At test time it "
    "sees only rasters. See baselines/imitation/distill.py."
)

ES_SCENES_DESCRIPTION = (
    "OpenAI-ES with one policy shared by the agents on the state vector, alpha 0.7, trained and "
    "played behind the project's ttc shield: 50 iterations of 8 antithetic pairs on one worker "
    "(baselines/scenes/train-es.sh). The roundabout and the merge from a fresh network; the "
    "figure eight (7 of 14 controlled) from a behaviour clone of FollowerStopper at U = 6.5 m/s "
    "(baselines/imitation/fs_clone.py), since from a fresh network its sluggish start locks the "
    "junction. See baselines/scenes/."
)

DESCRIPTIONS: dict[str, str] = {
    "es-scenes-ttc": ES_SCENES_DESCRIPTION,
    "es-seed": ES_DESCRIPTION,
    "es-city": ES_CITY_DESCRIPTION,
    "ppo-state": PPO_DESCRIPTION,
    "ppo-clone": PPO_CLONE_DESCRIPTION,
    "ppo-es": PPO_ES_DESCRIPTION,
    "dagger-es": DAGGER_ES_DESCRIPTION,
    "es-randomized": (
        "The seed's method (OpenAI-ES on the seed's CNN, alpha = 0.7, the same budget and seed as "
        "es-seed: 100 iterations on Circle, 50 on Cross) trained on perturbed episodes: "
        "udssc-bench train --randomize all (heterogeneous humans, sensor and actuation faults "
        "drawn per iteration)."
    ),
}
"""the reference entries' descriptions (``leaderboard baselines --entry NAME``)"""


def write_entry(
    root: Path,
    policies: dict[str, Path],
    name: str = "es-seed",
    description: str = ES_DESCRIPTION,
    shield: str = "none",
) -> Path:
    """A submission folder of trained policy files (one per track, exported to ONNX). Tracks of
    one scene and observation given the same file share one export named after the scene
    (``udssc.onnx``, ``circle-state.onnx``); where they are given different files, each is named
    after its track (``udssc-highshare-state-v2.onnx``). ``shield``: the safety layer every
    track declares (``none``: no declaration)."""
    folder = root / name

    def scene(track: str) -> str:
        spec = TRACKS[track]
        obs = "" if spec.observation == "raster" else f"-{spec.observation}"
        return spec.env_id.split("-v")[0] + obs

    sources: dict[str, set[Path]] = {}
    for track, path in policies.items():
        sources.setdefault(scene(track), set()).add(Path(path).resolve())
    tracks = {}
    for track, path in policies.items():
        stem = scene(track) if len(sources[scene(track)]) == 1 else track
        export(path, folder, stem)
        alpha = json.loads(path.with_suffix(".json").read_text())["env_config"]["alpha"]
        tracks[track] = (alpha, f"{stem}.onnx")
    atomic_write_text(folder / "submission.toml", _toml(name, description, tracks, shield))
    return folder
