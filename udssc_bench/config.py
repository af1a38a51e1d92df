"""Frozen, typed environment configuration.

Every knob of an env is a field of a frozen dataclass with a docstring-style comment and its unit in
its name. ``from_kwargs`` builds a config from keyword arguments and refuses unknown keys, so a typo
never silently falls back to a default. The CLI reads the same fields to generate its flags.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass, field, fields
from typing import Any, Self

from udssc_bench.errors import ConfigError
from udssc_bench.observations import OBSERVATIONS
from udssc_bench.rewards import FORMS
from udssc_bench.shields import SHIELDS

COLLISION_SCOPES = ("any", "augmented")


__all__ = ["COLLISION_SCOPES", "ConfigError", "EnvConfig", "parse_overrides"]


def parse_overrides(items: list[str]) -> dict[str, Any]:
    """Config fields from ``KEY=VALUE`` texts (the scripts' repeated ``--config``/``--set``), each
    value read as JSON where it parses (``7``, ``0.3``, ``true``), else kept as text
    (``shield=ttc``). An item without ``=`` raises :class:`ConfigError` naming it."""
    import json

    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"{item!r}: give KEY=VALUE, e.g. n_agents=7")
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out


@dataclass(frozen=True)
class EnvConfig:
    """Settings shared by every scene. Defaults follow the seed paper (see the env cards)."""

    alpha: float = field(default=0.0, metadata={"help": "augmentation coefficient α in [0, 1]"})
    n_humans: int = field(default=21, metadata={"help": "number of IDM human vehicles"})
    n_agents: int = field(default=1, metadata={"help": "number of augmented (controlled) vehicles"})
    horizon_steps: int = field(default=3000, metadata={"help": "simulated steps per episode"})
    warmup_steps: int = field(default=250, metadata={"help": "IDM-only steps before the episode"})
    step_length_s: float = field(default=0.1, metadata={"help": "SUMO step length [s]"})
    action_interval_s: float = field(
        default=1.0, metadata={"help": "simulated time one env step advances, action held [s]"}
    )
    speed_limit_mps: float = field(default=30.0, metadata={"help": "road speed limit [m/s]"})
    idm_v0_mps: float = field(default=30.0, metadata={"help": "IDM desired speed v0 [m/s]"})
    idm_s0_m: float = field(default=2.0, metadata={"help": "IDM minimum gap s0 [m]"})
    idm_T_s: float = field(default=1.0, metadata={"help": "IDM time headway T [s]"})
    idm_a_mps2: float = field(default=1.0, metadata={"help": "IDM maximum acceleration a [m/s²]"})
    idm_b_mps2: float = field(
        default=1.5, metadata={"help": "IDM comfortable deceleration b [m/s²]"}
    )
    idm_delta: float = field(default=4.0, metadata={"help": "IDM acceleration exponent δ"})
    noise_std: float = field(
        default=0.2, metadata={"help": "human acceleration noise σ, applied as σ·√dt·N(0,1); 0 off"}
    )
    human_driver: str = field(
        default="python",
        metadata={
            "help": "who computes the humans' IDM: python (numpy, applied as speeds) or "
            "sumo (SUMO's own IDM, the same parameters, the noise added to its speeds)"
        },
    )
    accel_min_mps2: float = field(
        default=-5.0, metadata={"help": "lower acceleration bound [m/s²]"}
    )
    accel_max_mps2: float = field(default=3.0, metadata={"help": "upper acceleration bound [m/s²]"})
    vehicle_length_m: float = field(default=5.0, metadata={"help": "vehicle length [m]"})
    vehicle_width_m: float = field(default=1.8, metadata={"help": "vehicle width [m]"})
    jitter_m: float = field(
        default=1.0, metadata={"help": "uniform ± jitter of the even initial spacing [m]"}
    )
    leader_lookahead_m: float = field(
        default=200.0, metadata={"help": "how far ahead a driver looks for its leader [m]"}
    )
    reward_beta: float = field(default=0.8, metadata={"help": "reward weight β of the mean speed"})
    reward_v_max_mps: float = field(
        default=30.0, metadata={"help": "reward normaliser v_max [m/s]"}
    )
    reward: str = field(
        default="seed",
        metadata={
            "help": "reward form: seed (the seed paper's) or flow (speed, dispersion and "
            "conflicts; the city's objective); see udssc_bench.rewards"
        },
    )
    reward_conflict_ttc_s: float = field(
        default=1.5,
        metadata={
            "help": "flow reward: an agent closing on its leader with time "
            "to collision below this is in a conflict [s]"
        },
    )
    reward_conflict_weight: float = field(
        default=5.0,
        metadata={
            "help": "flow reward: penalty per step for the share of agents "
            "in a conflict (all of them: −w per 0.1 s)"
        },
    )
    collision_penalty: float = field(
        default=-100.0, metadata={"help": "reward added on the step a collision happens"}
    )
    collision_scope: str = field(
        default="any",
        metadata={
            "help": "collisions that end the episode: any, or augmented (only those "
            "involving an augmented vehicle; others are counted as human_contacts)"
        },
    )
    delay_speed_fraction: float = field(
        default=0.1,
        metadata={
            "help": "a vehicle slower than this fraction of the speed limit "
            "counts as delayed (delay_veh_s) [0–1]"
        },
    )
    sumo_backend: str = field(
        default="auto",
        metadata={
            "help": "SUMO backend: auto (libsumo for a process's first live env, TraCI for "
            "more), libsumo or traci; the episodes are the same"
        },
    )
    shield: str = field(
        default="none",
        metadata={
            "help": "safety layer on the augmented vehicles' executed acceleration: "
            + ", ".join(SHIELDS)
            + " (udssc_bench.shields; none: off, every episode as before)"
        },
    )
    sumo_guard: bool = field(
        default=False,
        metadata={
            "help": "let SUMO's safe-speed guard override augmented vehicles (off: can crash)"
        },
    )
    observation: str = field(
        default="raster",
        metadata={
            "help": "what agents see: "
            + ", ".join(OBSERVATIONS)
            + " (udssc_bench.observations; raster: the seed's)"
        },
    )
    obs_radius_m: float = field(default=25.0, metadata={"help": "raster radius around the ego [m]"})
    obs_px_per_m: float = field(default=2.0, metadata={"help": "raster resolution [px/m]"})
    obs_frames: int = field(default=5, metadata={"help": "frames of history in an observation"})
    frame_interval_s: float = field(
        default=1.0, metadata={"help": "simulated time between two raster frames [s]"}
    )
    # Perturbations (udssc_bench.perturbations): all off by default ---------------------------
    human_spread: float = field(
        default=0.0,
        metadata={
            "help": "heterogeneous humans: each human's IDM T, a, b, s0, v0 times exp(spread·z), "
            "z ~ N(0,1) clipped to ±2, per vehicle and episode; 0 off"
        },
    )
    human_model: str = field(
        default="idm",
        metadata={
            "help": "humans' car-following model: idm (the env's), or SUMO's krauss or eidm "
            "(humans then driven by SUMO, with the idm_* a, b, T, s0, v0)"
        },
    )
    obs_noise_std: float = field(
        default=0.0,
        metadata={"help": "Gaussian noise on every observation value [share of its range]; 0 off"},
    )
    obs_drop_prob: float = field(
        default=0.0,
        metadata={"help": "chance a new frame is lost (the agent sees its last one again) [0–1)"},
    )
    obs_latency_frames: int = field(
        default=0, metadata={"help": "the agent sees the frame of this many frames ago [frames]"}
    )
    obs_pose_noise_m: float = field(
        default=0.0,
        metadata={
            "help": "ego pose error: rasters and grids shifted, the state's distances moved, by "
            "N(0, σ) per axis and frame [m]; 0 off"
        },
    )
    act_delay_steps: int = field(
        default=0,
        metadata={"help": "a correction takes effect this many env steps after it is sent"},
    )
    act_lag_s: float = field(
        default=0.0,
        metadata={"help": "first-order lag of the executed acceleration, time constant [s]; 0 off"},
    )
    act_noise_std_mps2: float = field(
        default=0.0,
        metadata={"help": "Gaussian noise on the executed acceleration, per SUMO step [m/s²]"},
    )

    def __post_init__(self) -> None:
        self._validate()

    # Validation -------------------------------------------------------------------------------
    def _validate(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            is_number = isinstance(value, int | float) and not isinstance(value, bool)
            if is_number and not math.isfinite(float(value)):
                raise ConfigError(f"{f.name}={value!r} is not a finite number")
        if not 0.0 <= self.alpha <= 1.0:
            raise ConfigError(
                f"alpha={self.alpha} is outside [0, 1]: α blends the IDM acceleration (α=0) with "
                "the learned correction (α=1); pick a value between them"
            )
        _positive(self, "horizon_steps", "step_length_s", "action_interval_s", "speed_limit_mps")
        _positive(self, "idm_v0_mps", "idm_T_s", "idm_a_mps2", "idm_b_mps2", "vehicle_length_m")
        _positive(self, "obs_radius_m", "obs_px_per_m", "obs_frames", "frame_interval_s")
        _positive(self, "reward_v_max_mps", "vehicle_width_m", "leader_lookahead_m")
        if self.n_agents < 1:
            raise ConfigError(f"n_agents={self.n_agents}: at least one augmented vehicle is needed")
        if self.n_humans < 0 or self.warmup_steps < 0 or self.noise_std < 0 or self.jitter_m < 0:
            raise ConfigError("n_humans, warmup_steps, noise_std and jitter_m must be ≥ 0")
        if not self.accel_min_mps2 < 0 < self.accel_max_mps2:
            raise ConfigError("need accel_min_mps2 < 0 < accel_max_mps2")
        if not 0.0 <= self.reward_beta <= 1.0:
            raise ConfigError(f"reward_beta={self.reward_beta} is outside [0, 1]")
        _choice(self, "reward", tuple(FORMS))
        _choice(self, "collision_scope", COLLISION_SCOPES)
        _choice(self, "observation", tuple(OBSERVATIONS))
        _choice(self, "shield", tuple(SHIELDS))
        _choice(self, "sumo_backend", ("auto", "libsumo", "traci"))
        _choice(self, "human_driver", ("python", "sumo"))
        _positive(self, "reward_conflict_ttc_s")
        if self.reward_conflict_weight < 0:
            raise ConfigError(f"reward_conflict_weight={self.reward_conflict_weight} must be ≥ 0")
        if not 0.0 < self.delay_speed_fraction <= 1.0:
            raise ConfigError(f"delay_speed_fraction={self.delay_speed_fraction} is outside (0, 1]")
        from udssc_bench.perturbations import Perturbation

        Perturbation.from_config(self)  # raises on a level out of range
        self.sim_steps_per_action  # noqa: B018 - raises when not a whole multiple
        self.sim_steps_per_frame  # noqa: B018

    @property
    def n_vehicles(self) -> int:
        """Total number of vehicles in the scene (humans + augmented)."""
        return self.n_humans + self.n_agents

    @functools.cached_property  # read twice per SUMO step on the hot path
    def sim_steps_per_action(self) -> int:
        """SUMO steps per env step (``action_interval_s / step_length_s``, a whole number)."""
        return _ratio(self.action_interval_s, self.step_length_s, "action_interval_s")

    @functools.cached_property
    def sim_steps_per_frame(self) -> int:
        """SUMO steps between two raster frames (``frame_interval_s / step_length_s``)."""
        return _ratio(self.frame_interval_s, self.step_length_s, "frame_interval_s")

    @property
    def obs_size_px(self) -> int:
        """Side of the square raster in pixels (2 · radius · resolution)."""
        return int(round(2 * self.obs_radius_m * self.obs_px_per_m))

    # Construction -----------------------------------------------------------------------------
    @classmethod
    def from_kwargs(cls, **kwargs: Any) -> Self:
        """Build a config from keyword arguments; unknown keys raise :class:`ConfigError`."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(kwargs) - known)
        if unknown:
            raise ConfigError(
                f"unknown config key(s) {unknown} for {cls.__name__}; "
                f"valid keys: {', '.join(sorted(known))}"
            )
        return cls(**kwargs)

    def replace(self, **changes: Any) -> Self:
        """A copy with some fields changed (validated like the constructor)."""
        return type(self).from_kwargs(**{**self.to_dict(), **changes})

    def to_dict(self) -> dict[str, Any]:
        """Plain-dict form for result files."""
        return dataclasses.asdict(self)


def _positive(cfg: EnvConfig, *names: str) -> None:
    for name in names:
        value = getattr(cfg, name)
        if not value > 0:
            raise ConfigError(f"{name}={value!r} must be > 0")


def _choice(cfg: EnvConfig, name: str, allowed: tuple[str, ...]) -> None:
    value = getattr(cfg, name)
    if value not in allowed:
        raise ConfigError(f"{name}={value!r}: choose one of {', '.join(allowed)}")


def _ratio(interval_s: float, step_s: float, name: str) -> int:
    n = interval_s / step_s
    k = int(round(n))
    if k < 1 or abs(n - k) > 1e-6:
        raise ConfigError(
            f"{name}={interval_s} s is not a whole multiple of step_length_s={step_s} s"
        )
    return k
