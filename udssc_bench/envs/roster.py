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
