"""Closed-city routes: seeded random walks, the fixed city loop, or a mix. Pure logic, no SUMO.

A random walk picks a random next edge at every junction (udssc-v1's only kind). The loop
(:data:`udssc_bench.sim.udssc_net.CITY_LOOP`) is driven round and round, so every loop vehicle
crosses the same roundabouts, merges and lane drop, as every vehicle on a ring crosses its wave.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

ROUTE_KINDS = ("random", "loop", "mix")
PLACEMENTS = ("random", "spaced")

Slot = tuple[str, int, float]
"""(edge id, lane index, position along the lane [m])"""


def random_walk(
    rng: np.random.Generator, succ: Mapping[str, Sequence[str]], start: str, n_edges: int
) -> list[str]:
    """``start`` and then ``n_edges`` edges, each a uniformly drawn successor of the last."""
    route = [start]
    for _ in range(n_edges):
        nxt = succ[route[-1]]
        route.append(nxt[int(rng.integers(len(nxt)))])
    return route


def loop_route(
    loop: Sequence[str], start: str, lengths_m: Mapping[str, float], min_length_m: float
) -> list[str]:
    """The loop from edge ``start`` round and round, at least ``min_length_m`` metres long."""
    j = list(loop).index(start)
    once = list(loop[j:]) + list(loop[:j])
    lap = sum(lengths_m[e] for e in loop)
    return once * (int(math.ceil(min_length_m / lap)) + 1)


def loop_offsets(loop: Sequence[str], lengths_m: Mapping[str, float]) -> dict[str, float]:
    """Where each loop edge starts along the loop [m] (the first edge at 0)."""
    out, s = {}, 0.0
    for e in loop:
        out[e] = s
        s += lengths_m[e]
    return out


def spaced(arc_m: np.ndarray, k: int) -> list[int]:
    """``k`` indices of ``arc_m`` (positions along the loop [m]) spread evenly around it in
    vehicle order: every (n / k)-th vehicle, starting from the first."""
    order = np.argsort(arc_m, kind="stable")
    picks = np.floor(np.arange(k) * (len(order) / k)).astype(int)
    return sorted(order[picks].tolist())


def n_on_loop(kind: str, loop_share: float, n: int) -> int:
    """How many of ``n`` vehicles drive the loop under route ``kind``."""
    return {"random": 0, "loop": n}.get(kind, int(round(loop_share * n)))


def choose_places(
    rng: np.random.Generator,
    slots: Sequence[Slot],
    loop: Sequence[str],
    n: int,
    kind: str,
    loop_share: float,
) -> tuple[list[Slot], list[bool]]:
    """``n`` distinct start places and, for each, whether its vehicle drives the loop.

    ``random``: places anywhere, no loop vehicle (one draw: udssc-v1's). ``loop``: places on the
    loop's lanes only. ``mix``: round(``loop_share``·n) places on the loop's lanes, then the rest
    anywhere else.
    """
    if kind == "random":
        chosen = rng.choice(len(slots), size=n, replace=False)
        return [slots[s] for s in chosen], [False] * n
    on = set(loop)
    on_loop = [i for i, s in enumerate(slots) if s[0] in on]
    n_loop = n_on_loop(kind, loop_share, n)
    if n_loop > len(on_loop):
        raise ValueError(f"{n_loop} vehicles do not fit on the loop ({len(on_loop)} places)")
    first = rng.choice(len(on_loop), size=n_loop, replace=False)
    picked = [on_loop[i] for i in first]
    rest = np.setdiff1d(np.arange(len(slots)), picked)
    if n - n_loop > len(rest):
        raise ValueError(f"{n} vehicles do not fit in the city")
    picked += rest[rng.choice(len(rest), size=n - n_loop, replace=False)].tolist()
    return [slots[i] for i in picked], [True] * n_loop + [False] * (n - n_loop)
