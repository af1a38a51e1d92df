"""Named perturbation presets: fixed levels for evaluation (``evaluate --perturb``), and
per-episode distributions for training (``train --randomize``).

Fixed levels (:data:`FIXED`), one preset per family, and ``all`` (humans, sensor and actuation
together; the robustness twin of a track):

| preset | changes |
|---|---|
| ``humans`` | ``human_spread`` 0.2 (each human's T, a, b, s₀, v₀ × e^(0.2·z), 95 % within ×0.67–1.49) |
| ``models`` | ``human_model`` krauss (SUMO's Krauss model drives the humans, the same a, b, T, s₀, v₀) |
| ``sensor`` | ``obs_noise_std`` 0.05, ``obs_drop_prob`` 0.1, ``obs_latency_frames`` 1, ``obs_pose_noise_m`` 0.5 |
| ``actuation`` | ``act_delay_steps`` 1, ``act_lag_s`` 0.5, ``act_noise_std_mps2`` 0.2 |
| ``scene`` | Circle ``ring_length_m`` 230 (a denser ring than the 260 m trained on); Cross ``n_humans`` 11 (13 nominal); the cities ``n_vehicles_total`` 70 (60 nominal) |
| ``all`` | ``humans`` + ``sensor`` + ``actuation`` |

Training distributions (:data:`RANDOMIZE`), drawn once per ES iteration (every candidate of an
iteration meets the same perturbation, as it meets the same episode seed):

| preset | draws |
|---|---|
| ``humans`` | ``human_spread`` ~ U[0, 0.3] |
| ``sensor`` | ``obs_noise_std`` ~ U[0, 0.1], ``obs_drop_prob`` ~ U[0, 0.2], ``obs_latency_frames`` ~ {0, 1, 2}, ``obs_pose_noise_m`` ~ U[0, 1] |
| ``actuation`` | ``act_delay_steps`` ~ {0, 1, 2}, ``act_lag_s`` ~ U[0, 1], ``act_noise_std_mps2`` ~ U[0, 0.4] |
| ``all`` | the three above, each family on with probability ½ (so nominal-like episodes stay in the mix) |

The model and scene families change what an env is built with (SUMO's vehicle types, the
network, the vehicle count), so they are evaluation presets only.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from udssc_bench.errors import ConfigError
from udssc_bench.perturbations import Perturbation

IN_EPISODE = ("humans", "sensor", "actuation")
"""the families one episode's options can set (``reset(options={"perturb": ...})``)"""

FIXED: dict[str, dict[str, Any]] = {
    "humans": {"human_spread": 0.2},
    "models": {"human_model": "krauss"},
    "sensor": {
        "obs_noise_std": 0.05,
        "obs_drop_prob": 0.1,
        "obs_latency_frames": 1,
        "obs_pose_noise_m": 0.5,
    },
    "actuation": {"act_delay_steps": 1, "act_lag_s": 0.5, "act_noise_std_mps2": 0.2},
}
FIXED["all"] = {**FIXED["humans"], **FIXED["sensor"], **FIXED["actuation"]}


def twin_levels(open_traffic: bool) -> dict[str, Any]:
    """A robustness twin's levels: ``all`` on a closed scene; sensor and actuation faults on an
    open one, whose vehicles come and go (heterogeneous humans need a closed scene)."""
    if open_traffic:
        return {**FIXED["sensor"], **FIXED["actuation"]}
    return dict(FIXED["all"])


def twin_levels_for(config: Any) -> dict[str, Any]:
    """:func:`twin_levels` for an env config: open where its ``traffic`` is ``"open"`` (the
    city's ``traffic="open"``, every open-road scene's class value), closed otherwise."""
    return twin_levels(getattr(config, "traffic", "closed") == "open")


SCENE: dict[str, dict[str, Any]] = {
    "circle-v0": {"ring_length_m": 230.0},
    "cross-v0": {"n_humans": 11},
    "udssc-v0": {"n_vehicles_total": 70},
    "udssc-v1": {"n_vehicles_total": 70},
    "udssc-v2": {"n_vehicles_total": 70},
}
"""the ``scene`` preset per env id"""

SCENE_FIELDS: dict[str, tuple[str, ...]] = {
    "circle-v0": ("ring_length_m", "n_humans"),
    "cross-v0": ("radius_m", "n_humans"),
    **{c: ("n_vehicles_total",) for c in ("udssc-v0", "udssc-v1", "udssc-v2")},
}
"""the scene fields ``--perturb key=value`` may set, per env id"""

FAMILIES = ("humans", "models", "sensor", "actuation", "scene", "all")


def fixed(preset: str, env_id: str) -> dict[str, Any]:
    """The config changes of a fixed preset on ``env_id`` (a full id)."""
    if preset == "scene":
        if env_id not in SCENE:
            raise ConfigError(f"no scene preset for {env_id}")
        return dict(SCENE[env_id])
    if preset not in FIXED:
        raise ConfigError(
            f"unknown perturbation preset {preset!r}: choose one of {', '.join(FAMILIES)}"
        )
    return dict(FIXED[preset])


def parse(text: str, env_id: str, cls: type) -> dict[str, Any]:
    """``--perturb``: comma-separated presets and ``key=value`` pairs (later ones win), e.g.
    ``sensor``, ``act_lag_s=1.0`` or ``humans,obs_latency_frames=2``, for ``env_id`` (a full id)
    and its config class ``cls``. Keys are the perturbation fields and the scene's own fields of
    :data:`SCENE_FIELDS`; values are typed by the field."""
    allowed = set(Perturbation.fields()) | set(SCENE_FIELDS.get(env_id, ()))
    out: dict[str, Any] = {}
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        if "=" not in part:
            out.update(fixed(part, env_id))
            continue
        key, _, value = part.partition("=")
        key = key.strip()
        if key not in allowed:
            raise ConfigError(
                f"--perturb: {key!r} is not a perturbation of {env_id}; use a preset "
                f"({', '.join(FAMILIES)}) or one of {', '.join(sorted(allowed))}"
            )
        default = getattr(cls(), key)
        try:
            out[key] = type(default)(value) if not isinstance(default, str) else value.strip()
        except ValueError:
            raise ConfigError(
                f"--perturb: {key}={value!r} is not a {type(default).__name__}"
            ) from None
    if not out:
        raise ConfigError("--perturb is empty: name a preset or key=value pairs")
    cls.from_kwargs(**out)  # each level checked now, not in a worker
    return out


RANDOMIZE = ("humans", "sensor", "actuation", "all")


def check_randomize(preset: str) -> str:
    """``preset`` if it is a training preset (:data:`RANDOMIZE`), else a one-line error."""
    if preset not in RANDOMIZE:
        raise ConfigError(
            f"--randomize {preset!r}: choose one of {', '.join(RANDOMIZE)} (the model and scene "
            "presets change how the env is built: evaluation only)"
        )
    return preset


def draw(preset: str, rng: np.random.Generator) -> dict[str, Any]:
    """One draw of a training preset (:data:`RANDOMIZE`): the episode's perturbation levels."""
    check_randomize(preset)
    families = [preset] if preset != "all" else [f for f in IN_EPISODE if rng.random() < 0.5]
    out: dict[str, Any] = {}
    for family in IN_EPISODE:  # a fixed order of draws, whichever families are on
        levels = _DRAWS[family](rng)
        if family in families:
            out.update(levels)
    return out


_DRAWS = {
    "humans": lambda rng: {"human_spread": float(rng.uniform(0.0, 0.3))},
    "sensor": lambda rng: {
        "obs_noise_std": float(rng.uniform(0.0, 0.1)),
        "obs_drop_prob": float(rng.uniform(0.0, 0.2)),
        "obs_latency_frames": int(rng.integers(0, 3)),
        "obs_pose_noise_m": float(rng.uniform(0.0, 1.0)),
    },
    "actuation": lambda rng: {
        "act_delay_steps": int(rng.integers(0, 3)),
        "act_lag_s": float(rng.uniform(0.0, 1.0)),
        "act_noise_std_mps2": float(rng.uniform(0.0, 0.4)),
    },
}
