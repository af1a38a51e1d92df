"""The whole scene, for PettingZoo's global ``state()`` and ``render_mode="rgb_array"``.

``state()``: float32 (M, 6), one row per vehicle in the env's roster order, padded with zero
rows: present (1), augmented (1/0), x, y [m] (network coordinates), speed [m/s], heading [rad,
clockwise from north]. M is the number of vehicles of a closed scene, and
``STATE_CAPACITY_FACTOR`` × ``n_vehicles_total`` with open traffic (rows beyond are dropped).

``render()``: uint8 (H, W, 3), the network from above at ``RENDER_PX_PER_M`` (north up): road
gray, humans white, agents red, each as its footprint.
"""

from __future__ import annotations

import cv2
import numpy as np
from gymnasium import spaces

from udssc_bench.raster import RoadMap, footprints

STATE_CAPACITY_FACTOR = 4
RENDER_PX_PER_M = 3.0
_ROAD_RGB, _HUMAN_RGB, _AGENT_RGB = (90, 90, 90), (235, 235, 235), (230, 40, 40)


def state_capacity(env) -> int:
    """Rows of the global state (see the module docstring)."""
    cfg = env.config
    n = getattr(cfg, "n_vehicles_total", cfg.n_vehicles)
    return n * STATE_CAPACITY_FACTOR if env.open_traffic() else n


def state_space(env) -> spaces.Box:
    m, v = state_capacity(env), env.config.speed_limit_mps
    low = np.tile(np.array([0, 0, -np.inf, -np.inf, 0, 0], np.float32), (m, 1))
    high = np.tile(np.array([1, 1, np.inf, np.inf, v, 2 * np.pi], np.float32), (m, 1))
    return spaces.Box(low, high, (m, 6), np.float32)


def state(env) -> np.ndarray:
    """The global state now (see the module docstring)."""
    ids, aug, centres, _, heading = env.vehicle_states()
    m = state_capacity(env)
    out = np.zeros((m, 6), np.float32)
    n = min(len(ids), m)
    out[:n, 0] = 1.0
    out[:n, 1] = aug[:n]
    out[:n, 2:4] = centres[:n]
    out[:n, 4] = np.clip(env.speeds[:n], 0.0, env.config.speed_limit_mps)
    out[:n, 5] = np.mod(heading[:n], 2 * np.pi)
    return out


class SceneRenderer:
    """Draws the scene from above; the road is drawn once."""

    def __init__(self, net_file) -> None:
        self.road = RoadMap.from_net(net_file, RENDER_PX_PER_M, 5.0)
        base = np.zeros((*self.road.image.shape, 3), np.uint8)
        base[self.road.image > 0] = _ROAD_RGB
        self.base = base

    def render(self, env) -> np.ndarray:
        cfg = env.config
        pos, heading = env.sim.poses(env.vehicle_ids)
        _, corners = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        aug = np.array([v in env.possible_agents for v in env.vehicle_ids], dtype=bool)
        img = self.base.copy()
        px = np.round(self.road.world_to_px(corners)).astype(np.int32)  # (N, 4, 2)
        for group, rgb in ((~aug, _HUMAN_RGB), (aug, _AGENT_RGB)):
            if group.any():
                cv2.fillPoly(img, list(px[group]), rgb)
        return img
