"""``"raster-marked"``: the seed's raster with lane-centre dashes drawn on the road.

Same space as ``"raster"``. Every lane carries 3 m dashes (gray 120) every 16 m along its centre
line, fixed to the road, so between two frames they shift by the distance the ego drove: its own
speed becomes visible, without aliasing up to 16 m per frame interval (16 m/s at 1 s: above the
city's 15 m/s limit and the speeds seen on Circle and Cross). The uniform road of the seed's
raster hides it.
"""

from __future__ import annotations

from udssc_bench.observations.raster import Raster

MARKING_PERIOD_M = 16.0


class MarkedRaster(Raster):
    """The raster with lane dashes every :data:`MARKING_PERIOD_M`."""

    name = "raster-marked"
    marking_period_m = MARKING_PERIOD_M
