"""The seed's policy network: raster → one acceleration correction a₊ [m/s²].

Default (the seed's released code): conv 8@4×4 → ReLU → max-pool 2 → conv 16@4×4 → ReLU →
max-pool 2 → dense 32 → ReLU → dense 1, squashed into (a_min, a_max) by a tanh scaled by a_max
above zero and by |a_min| below, so that an output of 0 is a correction of 0 m/s² (a policy near
its initialisation then drives like a damped IDM instead of braking to a halt).
Input: uint8 (B, S, S, F) rasters, scaled to [0, 1]; the network runs channels-last, which is the
memory layout the env already produces (and about 1.7× faster on CPU than channels-first).
About 250k parameters for (100, 100, 5), most in the first dense layer.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn


@dataclass(frozen=True)
class PolicyConfig:
    """Architecture of the CNN policy."""

    obs_size_px: int = 100
    """raster side S [px]"""
    obs_frames: int = 5
    """frames F per observation"""
    conv1_channels: int = 8
    conv2_channels: int = 16
    kernel_px: int = 4
    hidden: int = 32
    """width of the first dense layer"""
    a_min_mps2: float = -5.0
    a_max_mps2: float = 3.0

    def to_dict(self) -> dict:
        return asdict(self)


class CNNPolicy(nn.Module):
    """Shared-parameter policy: one forward pass for every agent of a decision."""

    def __init__(self, cfg: PolicyConfig) -> None:
        super().__init__()
        self.cfg = cfg
        k = cfg.kernel_px
        side = ((cfg.obs_size_px - k + 1) // 2 - k + 1) // 2
        if side < 1:
            raise ValueError(f"obs_size_px={cfg.obs_size_px} is too small for two {k}×{k} convs")
        self.net = nn.Sequential(
            nn.Conv2d(cfg.obs_frames, cfg.conv1_channels, k),
            nn.ReLU(),
            nn.MaxPool2d(2),
            nn.Conv2d(cfg.conv1_channels, cfg.conv2_channels, k),
            nn.ReLU(),
            nn.MaxPool2d(2),
            nn.Flatten(),
            nn.Linear(cfg.conv2_channels * side * side, cfg.hidden),
            nn.ReLU(),
            nn.Linear(cfg.hidden, 1),
        )
        self.to(memory_format=torch.channels_last)

    def forward(self, obs_bhwf: torch.Tensor) -> torch.Tensor:
        """uint8 (B, S, S, F) → a₊ (B,) float32 in (a_min, a_max) [m/s²]."""
        x = obs_bhwf.permute(0, 3, 1, 2).float().div_(255.0)  # a channels-last view, no copy
        t = torch.tanh(self.net(x)[:, 0])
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
        """PettingZoo-style: {agent: (S, S, F) uint8} → {agent: (1,) float32}, one batch."""
        if not obs:
            return {}
        agents = list(obs)
        batch = torch.from_numpy(np.stack([obs[a] for a in agents]))
        out = self.forward(batch).numpy()
        return {a: out[k : k + 1].astype(np.float32) for k, a in enumerate(agents)}


def initial_parameters(cfg: PolicyConfig, seed: int) -> np.ndarray:
    """Seeded initial parameter vector (PyTorch's default initialisation)."""
    gen_state = torch.random.get_rng_state()
    try:
        torch.manual_seed(seed)
        return CNNPolicy(cfg).get_flat()
    finally:
        torch.random.set_rng_state(gen_state)
