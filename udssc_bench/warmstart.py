"""Where training starts when no flag says: α, the first parameters and the shield, per scene.

On udssc-v2 a fresh network found no gain over IDM, with ES or PPO, and at the seed's α = 0.7
the zero correction alone costs a share of IDM's return (the measured runs:
``baselines/protocol-v4/README.md`` and ``baselines/es/udssc-v2-headline-before/``). From a
behaviour clone of FollowerStopper, 50 ES iterations on rasters ended near IDM on held-out seeds
(``baselines/es/udssc-v2-headline/``). So ``udssc-bench train`` on udssc-v2 starts, unless
``--init-policy`` says otherwise, from the project's best policy for the network of the chosen
observation type, shipped in ``udssc_bench/warmstarts/``: on rasters dagger-es's (the raster
CNN taught by es-city's state policy under randomised faults, ``baselines/imitation/``), on the
state vector the FollowerStopper clone (``baselines/imitation/fs-state-u6/``), at the α = 0.3
they were fitted for. ``--init-policy none`` starts from the seeded parameters, as do the other
observation types and networks that differ from the shipped one's (there at α = 0.3 too).

The city also trains behind the ``ttc`` shield unless ``--shield`` says otherwise: without one
every learned city policy loses to IDM on the twin's mild faults (``baselines/safety/``), and
the verdict pairs a shielded run against the unshielded host and against the shield's own
driver. Other scenes start as before: the seeded parameters at α = 0.7, no shield.
"""

from __future__ import annotations

import json
from pathlib import Path

TRAIN_ALPHA = 0.7
"""training α unless the scene says otherwise (the seed's best on Circle)"""
SCENE_TRAIN_ALPHA: dict[str, float] = {"udssc-v2": 0.3}
"""scenes whose training α differs: the city's clones were fitted, and its entries trained, at
0.3, where IDM keeps 70 % of every decision"""
SCENE_TRAIN_SHIELD: dict[str, str] = {"udssc-v2": "ttc"}
"""scenes that train behind a shield unless ``--shield`` is given (the env's own default stays
``"none"``)"""
FRESH = "none"
"""``--init-policy none``: the seeded initial parameters"""
WARMSTARTS = Path(__file__).parent / "warmstarts"
_CLONES: dict[tuple[str, str], str] = {
    ("udssc-v2", "raster"): "udssc-v2-raster-dagger-es.safetensors",
    ("udssc-v2", "state"): "udssc-v2-state-fs-clone.safetensors",
}


START_TEXT: dict[str, str] = {
    "udssc-v2-raster-dagger-es.safetensors": "dagger-es's raster policy",
    "udssc-v2-state-fs-clone.safetensors": "the behaviour clone of FollowerStopper",
}
"""how the start message names each shipped policy"""


def train_shield(env_id: str) -> str | None:
    """The shield a training run on ``env_id`` uses when no ``--shield`` is given (None: the
    env's default)."""
    return SCENE_TRAIN_SHIELD.get(env_id)


def shield_help() -> str:
    """The training shield per registered scene, as ``--help`` shows per-scene defaults."""
    from udssc_bench.registry import ENVS

    per: dict[str, list[str]] = {}
    for env_id in ENVS:
        per.setdefault(train_shield(env_id) or "none", []).append(env_id)
    return "; ".join(f"{', '.join(ids)}: {s}" for s, ids in per.items())


def train_alpha(env_id: str) -> float:
    """The α a training run on ``env_id`` (a canonical id) uses when no ``--alpha`` is given."""
    return SCENE_TRAIN_ALPHA.get(env_id, TRAIN_ALPHA)


def default_init_policy(env_id: str, env_cfg) -> Path | None:
    """The shipped policy file a run on ``env_id`` with config ``env_cfg`` starts from when no
    ``--init-policy`` is given; None (the seeded initial parameters) where none is shipped or
    where the run's network differs from the clone's (another raster size, frame count or
    action bounds), compared as :func:`udssc_bench.runs.init_theta` compares them. Needs torch
    where a clone is shipped (the network's description lives in :mod:`udssc_bench.nets`)."""
    name = _CLONES.get((env_id, env_cfg.observation))
    if name is None:
        return None
    from udssc_bench.nets import PolicyConfig, policy_config_for

    path = WARMSTARTS / name
    theirs = PolicyConfig.from_dict(
        json.loads(path.with_suffix(".json").read_text())["policy_config"]
    )
    return path if theirs.to_dict() == policy_config_for(env_cfg).to_dict() else None


def is_shipped(path: str | Path | None) -> bool:
    """Whether ``path`` is one of the shipped clones."""
    return path is not None and Path(path).parent == WARMSTARTS


def alpha_help() -> str:
    """Training α per registered scene, as ``--help`` shows per-scene defaults."""
    from udssc_bench.registry import ENVS

    per: dict[float, list[str]] = {}
    for env_id in ENVS:
        per.setdefault(train_alpha(env_id), []).append(env_id)
    return "; ".join(f"{', '.join(ids)}: {a}" for a, ids in per.items())
