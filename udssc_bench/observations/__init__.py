"""Observation types: what an agent sees, one module each, chosen by the config's ``observation``.

| name | space per agent | module |
|---|---|---|
| ``"raster"`` | uint8 (100, 100, 5): the seed's ego raster, 5 frames 1 s apart (default) | ``raster`` |
| ``"raster-marked"`` | the same with lane-centre dashes, so the ego's own speed shows across frames | ``marked`` |
| ``"state"`` | float32 (21,): ego speed, leader gap and relative speed, next node, a foe with priority, the 4 nearest vehicles | ``state`` |
| ``"grid"`` | float32 (25, 25, 3): ego-centred road, occupancy and speed channels, 2 m cells | ``grid`` |

A type reads the env's read-only view (:mod:`udssc_bench.envs.view`) and never changes it: the dynamics, rewards and metrics do not depend on the
choice (``tests/test_observations.py`` plays the same seed and actions through every type). A new
type is its module and one line here.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from udssc_bench.observations.base import ObservationType

OBSERVATIONS: dict[str, str] = {
    "raster": "udssc_bench.observations.raster:Raster",
    "raster-marked": "udssc_bench.observations.marked:MarkedRaster",
    "state": "udssc_bench.observations.state:StateVector",
    "grid": "udssc_bench.observations.grid:OccupancyGrid",
}
"""observation type name → ``module:class`` (imported when used)"""


def observation_class(name: str) -> type[ObservationType]:
    """The class of observation type ``name`` (see :data:`OBSERVATIONS`)."""
    module, cls = OBSERVATIONS[name].split(":")
    return getattr(importlib.import_module(module), cls)


def make_observation(cfg) -> ObservationType:
    """The observation type an env config names, built for that config (no SUMO needed)."""
    return observation_class(cfg.observation)(cfg)
