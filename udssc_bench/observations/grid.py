"""``"grid"``: an ego-centred occupancy grid with a speed channel, float32 (G, G, 3).

G = 2·``obs_radius_m`` / 2 m = 25 cells of 2 m, ego heading up (row 0 ahead), ego in the centre
cell. Channels: 0 road (1 where the cell centre lies on a lane or junction), 1 occupancy (1 where
a vehicle's centre lies in the cell, the ego included), 2 that vehicle's speed / speed limit
(the fastest when several share a cell). Sampled once per ``frame_interval_s``; no history.
"""

from __future__ import annotations

import numpy as np

from udssc_bench.observations.base import ObservationType
from udssc_bench.raster import RoadMap, footprints

CELL_M = 2.0


class OccupancyGrid(ObservationType):
    """See the module's docstring."""

    name = "grid"

    def __init__(self, cfg) -> None:
        super().__init__(cfg)
        self.g = g = max(1, int(round(2 * cfg.obs_radius_m / CELL_M)))
        self.frame_shape, self.dtype, self.low, self.high = (g, g, 3), np.float32, 0.0, 1.0
        half = g * CELL_M / 2
        centre = (np.arange(g) + 0.5) * CELL_M - half
        self._ahead = -centre[:, None] * np.ones(g)  # row 0 is ahead (+half)
        self._right = np.ones(g)[:, None] * centre[None, :]
        self._half = half
        self._road: RoadMap | None = None

    def frames(self, view, rows: np.ndarray) -> np.ndarray:
        cfg, g = self.cfg, self.g
        if self._road is None:
            self._road = RoadMap.from_net(view.net_file(), 1.0, cfg.obs_radius_m + 5.0)
        road = self._road
        pos, heading = view.sim.poses(view.ids)
        centres, _ = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        speed = view.speeds / cfg.speed_limit_mps
        out = np.zeros((len(rows), g, g, 3), np.float32)
        h_img, w_img = road.image.shape
        for k, i in enumerate(rows):
            h = heading[i]
            fwd, right = np.array([np.sin(h), np.cos(h)]), np.array([np.cos(h), -np.sin(h)])
            world = centres[i] + self._ahead[..., None] * fwd + self._right[..., None] * right
            col_row = np.floor(road.world_to_px(world)).astype(int)
            inside = (
                (col_row[..., 0] >= 0)
                & (col_row[..., 0] < w_img)
                & (col_row[..., 1] >= 0)
                & (col_row[..., 1] < h_img)
            )
            cr = np.where(inside[..., None], col_row, 0)
            out[k, ..., 0] = inside & (road.image[cr[..., 1], cr[..., 0]] > 0)
            d = centres - centres[i]
            a, r = d @ fwd, d @ right
            row = np.floor((self._half - a) / CELL_M).astype(int)
            col = np.floor((r + self._half) / CELL_M).astype(int)
            ok = (row >= 0) & (row < g) & (col >= 0) & (col < g)
            out[k, row[ok], col[ok], 1] = 1.0
            np.maximum.at(out[k, ..., 2], (row[ok], col[ok]), np.clip(speed[ok], 0.0, 1.0))
        return out
