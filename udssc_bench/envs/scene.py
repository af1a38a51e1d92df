"""The scene protocol: everything a scene (Circle, Cross, the city) may define, in one place.

:class:`~udssc_bench.envs.base.TrafficEnv` implements ``reset``/``step`` once for every scene and
calls these hooks; a scene module subclasses it and overrides only what is listed here
(``tests/test_envs.py`` checks that no scene overrides anything else). When each hook runs:

``reset``: ``place_vehicles`` → (all inserted) ``_after_insert`` → warm-up steps →
``_after_warmup`` → ``_once_per_frame`` → the first frames.

Every SUMO step of ``step``: ``_leaders`` (car following of the driven vehicles) →
``_may_meet_foes`` per agent (may skip SUMO's junction-foe query) → [open traffic:
``_before_sim_step``] → SUMO steps → [open traffic: ``_traffic_events`` with the vehicles that
entered and left] → ``_after_step`` with the new speeds → the reward, which counts
``_n_waiting`` vehicles at 0 m/s; every ``frame_interval_s``: ``_once_per_frame``, then the
frames. Every infos dict: ``_extra_infos``.

Class attributes: ``config_class`` (the scene's config), ``network_name`` (its folder in
``networks/``), ``lane_change_mode`` (SUMO's lane-change bits; 0: none), ``has_junctions``
(False skips the junction-foe query), ``zipper_junctions`` (the junction rule at zipper merges).

What the base offers a hook: ``self.view`` (:mod:`udssc_bench.envs.view`: the roster, speeds,
clock, read-only), ``self.sim`` (to add routes and vehicles and to query SUMO), ``self.config``,
and ``self._idle_step()`` (one SUMO step on IDM, no reward, for a scene that waits in
``_after_warmup``). A scene keeps its own state in attributes of its own and never writes the
base's.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from udssc_bench.sim.plain import PlainNetwork, networks_root

SCENE_HOOKS: tuple[str, ...] = (
    "network_sources",
    "open_traffic",
    "net_file",
    "place_vehicles",
    "_after_insert",
    "_after_warmup",
    "_once_per_frame",
    "_leaders",
    "_may_meet_foes",
    "_before_sim_step",
    "_traffic_events",
    "_after_step",
    "_n_waiting",
    "_extra_infos",
)
"""the hooks a scene may override (and nothing else of the base env)"""


class SceneHooks:
    """The scene protocol's defaults (see the module docstring for when each runs)."""

    lane_change_mode: ClassVar[int | None] = 0  # single-lane scenes: no lane changes at all
    has_junctions: ClassVar[bool] = True  # False skips the junction-foe query (a plain ring)
    zipper_junctions: ClassVar[bool] = False
    """True: where both links must respond (SUMO's zipper merges), an augmented driver's a₀
    yields to a foe only when the foe is nearer the merge (turns, as SUMO's zipper), instead of
    to every foe (which at a zipper fed by a queue would wait for ever)"""
    network_name: ClassVar[str] = ""
    """the scene's folder in ``networks/`` (``<name>/<name>.net.xml``)"""

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        """The plain-XML sources of the scene's committed network (``udssc-bench networks``)."""
        raise NotImplementedError

    def open_traffic(self) -> bool:
        """True: vehicles (and agents) enter and leave during the episode (see ``step``)."""
        return False

    def net_file(self) -> Path:
        """The .net.xml this scene runs on (default: its committed network)."""
        return networks_root() / self.network_name / f"{self.network_name}.net.xml"

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        """Add routes and vehicles to the fresh simulation; return vehicle ids in a fixed order.

        Augmented vehicles must use the ids in ``self.possible_agents`` and ``AUGMENTED_TYPE``.
        """
        raise NotImplementedError

    def _after_insert(self) -> None:
        """Run once all vehicles are in the simulation, before the warm-up."""

    def _after_warmup(self) -> None:
        """Run once the warm-up is over, right before the episode's first frame."""

    def _once_per_frame(self) -> None:
        """Run every ``frame_interval_s`` and once after the warm-up: slow bookkeeping of the
        dynamics and the metrics (resyncs, counters). Never depends on the observation."""

    def _leaders(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Leader speed [m/s] and bumper-to-bumper gap [m] (inf: none) of every driven vehicle;
        ``v`` holds every vehicle's speed (N,). The base env asks SUMO (its leader search along
        each route); scenes with a fixed order override it."""
        raise NotImplementedError

    def _may_meet_foes(self, i: int, dist_m: float) -> bool:
        """False only where SUMO's junction-foe query for roster row ``i`` within ``dist_m`` is
        sure to come back empty (the query is then skipped). Default: always ask."""
        return True

    def _before_sim_step(self) -> None:
        """Open traffic: run before each SUMO step (queue the vehicles due to enter)."""

    def _traffic_events(self, departed: tuple[str, ...], arrived: tuple[str, ...]) -> None:
        """Open traffic: vehicles SUMO inserted (``departed``) and removed at their exit
        (``arrived``) in the last step."""

    def _after_step(self, speeds: np.ndarray) -> None:
        """Run after each SUMO step with the new speeds [m/s] (N,)."""

    def _n_waiting(self) -> int:
        """Vehicles waiting to enter the simulation (open traffic), counted at 0 m/s."""
        return 0

    def _extra_infos(self) -> dict[str, Any]:
        """Scene-specific entries added to every agent's infos and episode metrics."""
        return {}
