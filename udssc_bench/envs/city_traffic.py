"""Open traffic in the city: gates, trips and seeded arrival times. Pure logic, no SUMO.

The MiniCity replica has no roads out of the city, so a handful of its perimeter edges act as
gates: a vehicle appears at the start of a gate edge (as if it came from outside) and leaves at
the end of another gate edge. A trip is the shortest path from where the vehicle starts to a
random "via" edge and from there to a random exit gate, so trips cross the city and differ.
"""

from __future__ import annotations

import heapq
from collections.abc import Mapping, Sequence

import numpy as np

GATES: tuple[str, ...] = (
    "e_12", "e_3",  # west side, between the west intersections
    "e_20", "e_35",  # north-west
    "e_48", "e_79",  # north-east
    "e_83", "e_84",  # east
    "e_28_b",  # south, between the roundabouts
    "e_53",  # south-east, towards the second roundabout
)  # fmt: skip
"""Perimeter edges, away from the roundabouts, that serve as entries and exits of the city's
open traffic (drawn in ``networks/udssc/udssc.png``)."""

AGENT_WINDOW = 0.5
"""Agents after the first enter at seeded times within this fraction of the horizon."""


def shortest_path(
    succ: Mapping[str, Sequence[str]], length_m: Mapping[str, float], start: str, goal: str
) -> list[str]:
    """Edges from ``start`` to ``goal`` (both included) with the least driven length [m].

    Raises ``ValueError`` when ``goal`` cannot be reached.
    """
    if start == goal:
        return [start]
    best = {start: 0.0}
    prev: dict[str, str] = {}
    heap = [(0.0, start)]
    while heap:
        d, e = heapq.heappop(heap)
        if e == goal:
            path = [goal]
            while path[-1] != start:
                path.append(prev[path[-1]])
            return path[::-1]
        if d > best[e]:
            continue
        for nxt in succ[e]:
            nd = d + length_m[nxt]
            if nd < best.get(nxt, float("inf")):
                best[nxt], prev[nxt] = nd, e
                heapq.heappush(heap, (nd, nxt))
    raise ValueError(f"edge {goal!r} cannot be reached from {start!r}")


def trip(
    rng: np.random.Generator,
    succ: Mapping[str, Sequence[str]],
    length_m: Mapping[str, float],
    start: str,
    gates: Sequence[str] = GATES,
) -> list[str]:
    """A seeded trip from edge ``start``: shortest path to a random via edge, then to a random
    exit gate other than ``start``."""
    edges = sorted(succ)
    via = edges[int(rng.integers(len(edges)))]
    exits = [g for g in gates if g != start]
    goal = exits[int(rng.integers(len(exits)))]
    first = shortest_path(succ, length_m, start, via)
    return first + shortest_path(succ, length_m, via, goal)[1:]


def arrivals(
    rng: np.random.Generator, n_steps: int, n_gates: int, rate_veh_per_h: float, step_s: float
) -> np.ndarray:
    """Seeded Poisson arrivals: a (n_steps, n_gates) bool array, True where a vehicle is due at a
    gate in that step; ``rate_veh_per_h`` is the total over all gates."""
    p = rate_veh_per_h / n_gates * step_s / 3600.0
    if not 0.0 <= p < 1.0:
        raise ValueError(
            f"inflow of {rate_veh_per_h} veh/h is more than one vehicle per gate and step"
        )
    return rng.random((n_steps, n_gates)) < p


def agent_entry_steps(rng: np.random.Generator, n_agents: int, horizon_steps: int) -> np.ndarray:
    """Episode steps at which agents 0 … n−1 are queued at their gates (n,), ascending: agent 0 at
    step 0, the others uniform over the first ``AGENT_WINDOW`` of the horizon."""
    later = np.sort(rng.integers(1, max(int(AGENT_WINDOW * horizon_steps), 2), n_agents - 1))
    return np.concatenate([[0], later]).astype(np.int64)
