"""The read-only view of a running env: what observations, the agent views, references and tools
may read of its inside, in one documented place.

:class:`~udssc_bench.envs.base.TrafficEnv` owns and writes its per-step state (the roster, the
speeds, the last step's leaders, the per-agent records); everyone else reads it through
``env.view`` (an :class:`EnvView`), never through the env's private attributes. The arrays are
the env's own, not copies (the hot path reads them every step, and the compiled kernels would
compile again for numpy's read-only arrays): read-only by contract, a reader never writes them.

Every array is aligned with the roster (:attr:`EnvView.ids`, N vehicles) or with the agent slots
(S = ``len(env.possible_agents)``), as each property says; A is the number of agents in the
simulation now, in slot order.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from udssc_bench.config import EnvConfig
    from udssc_bench.envs.roster import Roster, Turnover
    from udssc_bench.sim.connection import SumoSim


class AgentRecords(NamedTuple):
    """What each agent slot did at the last SUMO step, (S,) each."""

    a_plus: np.ndarray
    """the correction a₊ it holds [m/s²] (nan: it has not acted yet)"""
    a0: np.ndarray
    """its IDM acceleration a₀ [m/s²], clipped to the action bounds"""
    a: np.ndarray
    """the acceleration it executed [m/s²]"""
    exit_speed: np.ndarray
    """its last speed, for agents that left the simulation [m/s]"""


class Follow(NamedTuple):
    """The car following of the driven vehicles at the last SUMO step (D,) each: the speeds the
    step started from, the real leaders' speeds [m/s] and bumper-to-bumper gaps [m] (inf: no
    leader; virtual junction stops not included)."""

    v: np.ndarray
    v_lead: np.ndarray
    gap: np.ndarray


class EnvView:
    """Read-only access to a running :class:`~udssc_bench.envs.base.TrafficEnv`'s inside.

    Cheap to hold: it keeps only the env and reads its current state on every access, so one
    view stays valid across steps and episodes.
    """

    __slots__ = ("_env",)

    def __init__(self, env: Any) -> None:
        """``env``: the :class:`~udssc_bench.envs.base.TrafficEnv` to view (not imported here:
        the base imports this module)."""
        self._env = env

    # The roster --------------------------------------------------------------------------------
    @property
    def roster(self) -> Roster:
        """Who is in the simulation (:class:`~udssc_bench.envs.roster.Roster`; do not modify)."""
        return self._env._roster  # noqa: SLF001 - the view is the env's one reader

    @property
    def ids(self) -> Sequence[str]:
        """Every vehicle in the simulation, in the env's fixed order (N,) (do not modify)."""
        return self._env._roster.ids  # noqa: SLF001

    @property
    def index(self) -> Mapping[str, int]:
        """Vehicle id → its row in :attr:`ids`."""
        return self._env._roster.index  # noqa: SLF001

    @property
    def agents(self) -> Sequence[str]:
        """The agents in the simulation, in slot order (A,)."""
        return self._env._roster.agents  # noqa: SLF001

    @property
    def agent_rows(self) -> np.ndarray:
        """Their rows in :attr:`ids`, (A,) int64."""
        return self._env._roster.agent_idx  # noqa: SLF001

    @property
    def agent_slots(self) -> np.ndarray:
        """Their slots (index in ``possible_agents``), (A,) int64."""
        return self._env._roster.agent_slots  # noqa: SLF001

    @property
    def driven(self) -> slice | np.ndarray:
        """The roster rows the env drives (IDM + noise, the α-blend): every vehicle
        (``slice(None)``), or the agents' rows when SUMO drives the humans."""
        return self._env._drv  # noqa: SLF001

    @property
    def clock(self) -> int:
        """SUMO steps the env has driven since the vehicles were inserted (warm-up included)."""
        return self._env._clock  # noqa: SLF001

    # Per-step arrays ---------------------------------------------------------------------------
    @property
    def speeds(self) -> np.ndarray:
        """Every vehicle's speed now, aligned with :attr:`ids`, (N,) [m/s]."""
        return self._env._speeds  # noqa: SLF001

    @property
    def last_follow(self) -> Follow | None:
        """The last SUMO step's car following (None before the first acting step)."""
        f = self._env._last_follow  # noqa: SLF001
        return None if f is None else Follow(*f)

    @property
    def records(self) -> AgentRecords:
        """Per agent slot: correction, a₀, executed acceleration, exit speed (S,) each."""
        e = self._env
        e._flush_accelerations()  # noqa: SLF001 - the records are written when first read
        arrays = (e._a_plus, e._a0_slot, e._a_slot, e._turnover.exit_speed)  # noqa: SLF001
        return AgentRecords(*arrays)

    @property
    def terms(self) -> Mapping[str, float]:
        """The last env step's reward terms, each summed over its SUMO steps, and the collision
        penalty (:data:`udssc_bench.rewards.INFO_KEYS` names them)."""
        return self._env._terms  # noqa: SLF001

    @property
    def turnover(self) -> Turnover:
        """Who entered and left in the last env step (:class:`~udssc_bench.envs.roster.Turnover`;
        do not modify)."""
        return self._env._turnover  # noqa: SLF001

    def follow(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Own speed, leader speed [m/s] and bumper gap [m] (inf: none) of the vehicles in roster
        ``rows`` that the env drives, now (A,) each (asks SUMO for the leaders)."""
        return self._env.follow(rows)

    # The scene ---------------------------------------------------------------------------------
    @property
    def config(self) -> EnvConfig:
        return self._env.config

    @property
    def sim(self) -> SumoSim:
        """The SUMO connection, for position, heading and route queries (never step or set)."""
        return self._env.sim

    @property
    def has_junctions(self) -> bool:
        return self._env.has_junctions

    def net_file(self) -> Path:
        return self._env.net_file()

    def draw_frames(self, rows: np.ndarray | None = None) -> np.ndarray:
        """One true observation frame (no sensor faults) per agent in the simulation, or per roster
        row in ``rows``: (A, *frame_shape) of the env's observation type."""
        e = self._env
        return e.observation_type.frames(self, self.agent_rows if rows is None else rows)
