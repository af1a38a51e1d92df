"""Policy networks, sized from an observation space: observation → one acceleration correction a₊.

- Images (H, W, C) — rasters, grids: the seed's CNN (its released code): conv 8@4×4 → ReLU →
  max-pool 2 → conv 16@4×4 → ReLU → max-pool 2 → dense 32 → ReLU → dense 1, run channels-last
  (the env's layout, ≈ 1.7× faster on CPU than channels-first). ≈ 250k parameters for
  (100, 100, 5), most in the first dense layer.
- Vectors (D,) — the state observation: an MLP D → 64 → 64 → 1 with tanh hidden layers, its last
  layer initialised at 1 % of PyTorch's default so that a fresh policy's correction is near 0
  (with the default, inputs scaled to [−1, 1] give ±1–2 m/s² from the start, and ES at α = 0.7
  began with a collision in almost every episode).

Inputs are divided by ``input_divisor`` (255 for uint8 rasters, each feature's upper bound for
vectors). The output is squashed into (a_min, a_max) by a tanh scaled by a_max above zero and by
|a_min| below, so an output of 0 is a correction of 0 m/s² (a fresh policy drives like a damped
IDM instead of braking to a halt).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import torch
from torch import nn


@dataclass(frozen=True)
class PolicyConfig:
    """Architecture of a policy network (its input follows from the observation space)."""

    obs_shape: tuple[int, ...] = (100, 100, 5)
    """one agent's observation: (H, W, C) for the CNN, (D,) for the MLP"""
    input_divisor: tuple[float, ...] = (255.0,)
    """inputs are divided by this (one value, or one per vector feature)"""
    conv1_channels: int = 8
    conv2_channels: int = 16
    kernel_px: int = 4
    hidden: int = 32
    """width of the CNN's dense layer"""
    mlp_hidden: tuple[int, ...] = (64, 64)
    a_min_mps2: float = -5.0
    a_max_mps2: float = 3.0

    @property
    def kind(self) -> str:
        """ "cnn" for images, "mlp" for vectors."""
        return "cnn" if len(self.obs_shape) == 3 else "mlp"

    @property
    def input_dtype(self) -> Any:
        """uint8 rasters (divisor 255), float32 otherwise."""
        return np.uint8 if self.input_divisor == (255.0,) else np.float32

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> PolicyConfig:
        """From :meth:`to_dict` (JSON lists become tuples); older files gave the raster as
        ``obs_size_px`` and ``obs_frames``."""
        d = dict(d)
        if "obs_size_px" in d:
            s, f = d.pop("obs_size_px"), d.pop("obs_frames", 5)
            d["obs_shape"] = (s, s, f)
        for key in ("obs_shape", "input_divisor", "mlp_hidden"):
            if key in d:
                d[key] = tuple(d[key])
        return cls(**d)

    @classmethod
    def for_space(cls, space, a_min_mps2: float, a_max_mps2: float) -> PolicyConfig:
        """The default network for an observation Box and the action bounds."""
        if space.dtype == np.uint8:
            divisor = (255.0,)
        elif len(space.shape) == 1:
            high = np.maximum(np.abs(space.low), np.abs(space.high)).astype(float)
            divisor = tuple(float(h) if np.isfinite(h) and h > 0 else 1.0 for h in high)
        else:
            divisor = (1.0,)
        return cls(
            obs_shape=tuple(int(x) for x in space.shape),
            input_divisor=divisor,
            a_min_mps2=a_min_mps2,
            a_max_mps2=a_max_mps2,
        )


class FlatPolicy(nn.Module):
    """Shared-parameter policy: one forward pass for every agent of a decision; parameters as
    one flat vector for ES."""

    def __init__(self, cfg: PolicyConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.register_buffer(
            "divisor", torch.tensor(cfg.input_divisor, dtype=torch.float32), persistent=False
        )

    def features(self, x: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """(B, *obs_shape) → a₊ (B,) float32 in (a_min, a_max) [m/s²]."""
        t = torch.tanh(self.features(obs)[:, 0])
        return torch.where(t >= 0, self.cfg.a_max_mps2 * t, -self.cfg.a_min_mps2 * t)

    @property
    def n_params(self) -> int:
        return sum(p.numel() for p in self.parameters())

    def get_flat(self) -> np.ndarray:
        """All parameters as one float32 vector (d,)."""
        # reshape, not view: channels-last conv weights are not contiguous (logical order kept)
        return torch.cat([p.detach().reshape(-1) for p in self.parameters()]).numpy().copy()

    def set_flat(self, theta: np.ndarray) -> None:
        """Load a flat float32 vector (d,) into the parameters."""
        if theta.shape != (self.n_params,):
            raise ValueError(
                f"parameter vector has shape {theta.shape}, expected ({self.n_params},)"
            )
        flat = torch.from_numpy(np.ascontiguousarray(theta, np.float32))
        offset = 0
        with torch.no_grad():
            for p in self.parameters():
                p.copy_(flat[offset : offset + p.numel()].view(p.shape))
                offset += p.numel()

    @torch.inference_mode()
    def act(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """PettingZoo-style: {agent: observation} → {agent: (1,) float32}, one batch."""
        if not obs:
            return {}
        agents = list(obs)
        batch = torch.from_numpy(np.stack([obs[a] for a in agents]))
        out = self.forward(batch).numpy()
        return {a: out[k : k + 1].astype(np.float32) for k, a in enumerate(agents)}


class CNNPolicy(FlatPolicy):
    """The seed's CNN over (B, H, W, C) images (see the module docstring)."""

    def __init__(self, cfg: PolicyConfig) -> None:
        super().__init__(cfg)
        h, w, c = cfg.obs_shape
        k = cfg.kernel_px
        side_h = ((h - k + 1) // 2 - k + 1) // 2
        side_w = ((w - k + 1) // 2 - k + 1) // 2
        if min(side_h, side_w) < 1:
            raise ValueError(f"obs_shape={cfg.obs_shape} is too small for two {k}×{k} convs")
        self.net = nn.Sequential(
            nn.Conv2d(c, cfg.conv1_channels, k),
            nn.ReLU(),
            nn.MaxPool2d(2),
            nn.Conv2d(cfg.conv1_channels, cfg.conv2_channels, k),
            nn.ReLU(),
            nn.MaxPool2d(2),
            nn.Flatten(),
            nn.Linear(cfg.conv2_channels * side_h * side_w, cfg.hidden),
            nn.ReLU(),
            nn.Linear(cfg.hidden, 1),
        )
        self.to(memory_format=torch.channels_last)

    def features(self, obs_bhwc: torch.Tensor) -> torch.Tensor:
        x = obs_bhwc.permute(0, 3, 1, 2).float().div_(self.divisor)  # channels-last view, no copy
        return self.net(x)


class MLPPolicy(FlatPolicy):
    """An MLP over (B, D) vectors (see the module docstring)."""

    def __init__(self, cfg: PolicyConfig) -> None:
        super().__init__(cfg)
        layers: list[nn.Module] = []
        width = cfg.obs_shape[0]
        for h in cfg.mlp_hidden:
            layers += [nn.Linear(width, h), nn.Tanh()]
            width = h
        last = nn.Linear(width, 1)
        with torch.no_grad():  # a fresh MLP starts near a zero correction, as the CNN does
            last.weight.mul_(0.01)
            last.bias.zero_()
        self.net = nn.Sequential(*layers, last)

    def features(self, obs_bd: torch.Tensor) -> torch.Tensor:
        return self.net(obs_bd.float() / self.divisor)


def build_policy(cfg: PolicyConfig) -> FlatPolicy:
    """The network for ``cfg``: a CNN for images, an MLP for vectors."""
    return CNNPolicy(cfg) if cfg.kind == "cnn" else MLPPolicy(cfg)


def initial_parameters(cfg: PolicyConfig, seed: int) -> np.ndarray:
    """Seeded initial parameter vector (PyTorch's default initialisation)."""
    gen_state = torch.random.get_rng_state()
    try:
        torch.manual_seed(seed)
        return build_policy(cfg).get_flat()
    finally:
        torch.random.set_rng_state(gen_state)


def policy_config_for(env_cfg) -> PolicyConfig:
    """The default network for an env's observation space and action bounds."""
    from udssc_bench.observations import make_observation

    space = make_observation(env_cfg).space()
    return PolicyConfig.for_space(space, env_cfg.accel_min_mps2, env_cfg.accel_max_mps2)
