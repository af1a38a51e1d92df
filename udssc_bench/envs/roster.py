"""Who is in the simulation: the vehicle order the env's arrays follow, and the agents among them.

Pure bookkeeping, no SUMO. In a closed scene the roster is set once per episode; in open traffic
it changes whenever SUMO inserts or removes vehicles, and every per-vehicle array the env keeps
(speeds, leaders) follows :attr:`Roster.ids` after :meth:`Roster.update`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class Roster:
    """Vehicle ids in a fixed order (N,), and the agents among them in slot order.

    ``slot`` of an agent is its position in ``possible_agents``; it indexes the env's per-agent
    state (frame history, held action) and never changes, so ids are never reused.
    """

    def __init__(self, possible_agents: Sequence[str], ids: Sequence[str] = ()) -> None:
        self.possible_agents = list(possible_agents)
        self.slot = {a: k for k, a in enumerate(self.possible_agents)}
        self.set(ids)

    def set(self, ids: Sequence[str]) -> None:
        """Replace the whole vehicle list."""
        self.ids: list[str] = list(ids)
        self.index = {v: i for i, v in enumerate(self.ids)}
        self.agents = [a for a in self.possible_agents if a in self.index]
        """agents in the simulation, in slot order"""
        self.agent_idx = np.array([self.index[a] for a in self.agents], dtype=np.int64)
        """their positions in ``ids`` (A,)"""
        self.agent_slots = np.array([self.slot[a] for a in self.agents], dtype=np.int64)
        """their slots (A,)"""
        n = len(self.possible_agents)
        self.all_slots = len(self.agents) == n and bool(np.array_equal(self.agent_slots, range(n)))
        """every agent is in the simulation, in slot order (the frame history's fast path)"""

    def update(self, departed: Sequence[str], arrived: Sequence[str]) -> tuple[list, list]:
        """Apply one simulation step's insertions and removals; return (agents that entered,
        agents that left), each in slot order. Remaining vehicles keep their relative order
        and new ones are appended."""
        gone, new = set(arrived), set(departed)
        ids = [v for v in self.ids if v not in gone]
        ids += [v for v in departed if v not in self.index and v not in gone]
        entered = [a for a in self.possible_agents if a in new and a not in gone]
        left = [a for a in self.possible_agents if a in gone and a in self.index]
        self.set(ids)
        return entered, left


class Turnover:
    """Open traffic's bookkeeping of agents coming and going, beside the roster (no SUMO).

    Per env step: the agents that ``entered`` and ``left``; per agent slot: the speed it had when
    it left (``exit_speed``, (S,) [m/s]) and the observation it saw last (``final_obs``, returned
    once more in the step it leaves); ``pending``: slots of agents in the simulation whose frame
    history has no frame yet (their first frame fills it). A closed scene uses only ``pending``
    (every agent's first frame at reset).
    """

    def __init__(self, n_slots: int) -> None:
        self.exit_speed = np.zeros(n_slots)
        self.final_obs: dict[str, np.ndarray] = {}
        self.pending: set[int] = set()
        self.entered: list[str] = []
        self.left: list[str] = []

    def new_step(self) -> None:
        """Forget the last env step's comings and goings."""
        self.entered, self.left = [], []

    def leaving(self, agent: str, slot: int, speed_mps: float, last_obs: np.ndarray) -> None:
        """Agent ``agent`` (in ``slot``) is about to leave: keep its speed and last observation."""
        self.exit_speed[slot] = speed_mps
        self.final_obs[agent] = last_obs

    def moved(self, entered: Sequence[str], left: Sequence[str], slot: dict[str, int]) -> None:
        """Record one SUMO step's entries and exits (agent ids in slot order)."""
        self.pending.update(slot[a] for a in entered)
        self.pending.difference_update(slot[a] for a in left)
        self.entered += entered
        self.left += left
