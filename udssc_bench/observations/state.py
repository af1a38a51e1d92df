"""``"state"``: a documented vector of what a driver knows, float32 (5 + 4·K,) with K = 4.

| index | entry | unit | range |
|---|---|---|---|
| 0 | ego speed | m/s | [0, speed limit] |
| 1 | bumper-to-bumper gap to the leader (100 when none within 100 m) | m | [0, 100] |
| 2 | leader speed − ego speed (0 when none) | m/s | [−limit, limit] |
| 3 | distance to the end of the ego's lane, i.e. the next node (capped) | m | [0, 100] |
| 4 | 1 when a vehicle on a conflicting junction link within 50 m has priority over the ego | – | {0, 1} |
| 5 + 4k … | k-th nearest other vehicle within ``obs_radius_m`` (centre to centre): ahead, right [m] in the ego's frame, its speed [m/s], 1 (zeros when fewer than K) | m, m, m/s, – | [−r, r], [−r, r], [0, limit], {0, 1} |

Sampled once per ``frame_interval_s``, like the raster; no history. Ego frame: "ahead" along the
ego's heading, "right" to its right.
"""

from __future__ import annotations

import numpy as np

from udssc_bench.observations.base import ObservationType
from udssc_bench.raster import footprints

K_NEAREST = 4
CAP_M = 100.0
FOE_LOOKAHEAD_M = 50.0


class StateVector(ObservationType):
    """See the module's table."""

    name = "state"

    def __init__(self, cfg) -> None:
        super().__init__(cfg)
        v, r = cfg.speed_limit_mps, cfg.obs_radius_m
        low = [0.0, 0.0, -v, 0.0, 0.0] + [-r, -r, 0.0, 0.0] * K_NEAREST
        high = [v, CAP_M, v, CAP_M, 1.0] + [r, r, v, 1.0] * K_NEAREST
        self.low, self.high = np.array(low, np.float32), np.array(high, np.float32)
        self.frame_shape, self.dtype = (len(low),), np.float32

    def frames(self, view, rows: np.ndarray) -> np.ndarray:
        cfg = self.cfg
        ids = view.ids
        speeds = view.speeds
        v, v_lead, gap = view.follow(rows)
        pos, heading = view.sim.poses(ids)
        centres, _ = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        vids = [ids[i] for i in rows]
        out = np.zeros((len(rows), self.frame_shape[0]), np.float32)
        has_leader = np.isfinite(gap) & (gap < CAP_M)
        out[:, 0] = v
        out[:, 1] = np.where(has_leader, np.clip(gap, 0.0, CAP_M), CAP_M)
        out[:, 2] = np.where(has_leader, v_lead - v, 0.0)
        out[:, 3] = np.clip(view.sim.lane_remaining(vids), 0.0, CAP_M)
        if view.has_junctions:
            out[:, 4] = [
                _foe_has_priority(view.sim.junction_foes(vid, FOE_LOOKAHEAD_M)) for vid in vids
            ]
        r2 = cfg.obs_radius_m**2
        for k, i in enumerate(rows):
            d = centres - centres[i]
            dist2 = np.einsum("ij,ij->i", d, d)
            dist2[i] = np.inf
            near = np.argsort(dist2, kind="stable")[:K_NEAREST]
            near = near[dist2[near] <= r2]
            h = heading[i]
            ahead = d[near, 0] * np.sin(h) + d[near, 1] * np.cos(h)
            right = d[near, 0] * np.cos(h) - d[near, 1] * np.sin(h)
            block = np.stack([ahead, right, speeds[near], np.ones(near.size)], axis=1)
            out[k, 5 : 5 + 4 * near.size] = block.ravel()
        return np.clip(out, self.low, self.high)


def _foe_has_priority(foes: list[tuple]) -> float:
    """1.0 when SUMO says the ego must respond to a foe that has not cleared the conflict."""
    return float(any(f[7] and f[4] > 0.0 for f in foes))
