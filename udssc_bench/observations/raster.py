"""``"raster"``: the seed's ego-centric grayscale raster (default).

uint8 (S, S, F), S = 2·``obs_radius_m``·``obs_px_per_m`` (100), F = ``obs_frames`` (5), one frame
per ``frame_interval_s`` (1 s), newest last; ego heading up, masked to a disc. Gray levels: 0 off
the road, 80 road, 170 other vehicles, 255 the ego (:mod:`udssc_bench.raster`).
"""

from __future__ import annotations

import numpy as np

from udssc_bench.observations.base import ObservationType
from udssc_bench.raster import EgoRasterizer, RoadMap, footprints


class Raster(ObservationType):
    """The seed's raster; :attr:`marking_period_m` adds lane dashes (see ``marked``)."""

    name = "raster"
    marking_period_m: float | None = None

    def __init__(self, cfg) -> None:
        super().__init__(cfg)
        s = cfg.obs_size_px
        self.frame_shape, self.dtype, self.low, self.high = (s, s, 1), np.uint8, 0, 255
        self.history = cfg.obs_frames
        self._rasterizer: EgoRasterizer | None = None

    def rasterizer(self, net_file) -> EgoRasterizer:
        """The ego rasterizer of the scene's network (its road map is drawn on first use)."""
        if self._rasterizer is None:
            cfg = self.cfg
            road = RoadMap.from_net(
                net_file,
                cfg.obs_px_per_m,
                cfg.obs_radius_m + 5.0,
                marking_period_m=self.marking_period_m,
            )
            self._rasterizer = EgoRasterizer(
                road, cfg.obs_radius_m, cfg.vehicle_length_m, cfg.vehicle_width_m
            )
        return self._rasterizer

    def frames(self, view, rows: np.ndarray) -> np.ndarray:
        cfg = self.cfg
        ids = view.ids
        ras = self._rasterizer or self.rasterizer(view.net_file())
        pos = view.sim.positions(ids)
        rows = np.asarray(rows, dtype=np.int64)
        at = rows.tolist()
        if len(ids) >= _SELECT_FROM:  # only vehicles some agent may see: fewer SUMO calls
            seen = ras.visible(pos, rows)
            heading = view.sim.headings([ids[i] for i in seen.tolist()])
            pos, at = pos[seen], np.searchsorted(seen, rows).tolist()
        else:
            heading = view.sim.headings(ids)
        centres, corners = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        out = np.empty((len(rows), ras.size, ras.size, 1), dtype=np.uint8)
        for k, i in enumerate(at):
            ras.render_into(out[k, ..., 0], i, centres, corners, heading)
        return out


_SELECT_FROM = 40
"""vehicles from which choosing the visible ones pays: below, reading every heading (≈ 0.2 µs
each) costs less than the choice (≈ 4 µs; measured on Circle's 22 and Cross's 14 vehicles)"""
