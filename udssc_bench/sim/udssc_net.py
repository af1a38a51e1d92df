"""The UDSSC network: the public MiniCity replica's geometry → SUMO plain XML.

Source: ``shared/reference/udssc_minicity.json`` (Flow project, ``flow/networks/minicity.py`` at
a511c41c, MIT licence), committed here as ``networks/udssc/minicity.json`` with its provenance.
45 nodes, 95 edges, two two-lane roundabouts, nine priority intersections, three lane drops.

Choices of the city network (versioned with the env, udssc-v0 and later):
- speed limit 15 m/s on every edge (the replica's 30 m/s is a highway speed in a small city);
- edge lengths follow the geometry: the replica's hand-set ``length_m`` overrides are not used,
  so a vehicle's drawn position and its speed agree;
- u-turns removed (``--no-turnarounds``);
- the nine intersections and the lane-drop junctions are **all-way stops** (first come, first
  served), not the replica's priority junctions: with 60 vehicles on random routes the priority
  rule deadlocked the city within minutes on some seeds (left-turners waiting inside the
  junction block the stream they yield to), even with SUMO's own IDM; roundabouts and merges
  keep priority (circulating traffic first);
- of the replica's 29 explicit lane-to-lane links, the ones that let the *left* lane of a two-lane
  edge take the *right-hand* branch of a split while the right lane takes the left-hand branch are
  dropped (4 links, at both roundabouts and at e_94): those paths cross inside the junction, and
  SUMO does not order links from the same edge, so vehicles on them collide side by side.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from udssc_bench.sim.plain import PlainNetwork, fmt_points, networks_root, wrap_xml

UDSSC_SPEED_LIMIT_MPS = 15.0


def geometry_file() -> Path:
    """The committed copy of the replica's geometry."""
    return networks_root() / "udssc" / "minicity.json"


def node_type(node_id: str) -> str:
    """All-way stops at the nine intersections (``n_i*``) and the lane-drop junctions
    (``n_b*``); priority junctions (roundabouts, merges, shape points) elsewhere."""
    return "allway_stop" if node_id.startswith(("n_i", "n_b")) else "priority"


def _heading(points: list[list[float]], at_end: bool) -> float:
    (x0, y0), (x1, y1) = (points[-2], points[-1]) if at_end else (points[0], points[1])
    return math.atan2(y1 - y0, x1 - x0)


def non_crossing(data: dict) -> list[dict]:
    """The explicit connections minus those where the left lane takes the right-hand branch."""
    nodes = {n["id"]: (n["x"], n["y"]) for n in data["nodes"]}
    shapes = {e["id"]: e.get("shape") or [nodes[e["from"]], nodes[e["to"]]] for e in data["edges"]}

    def turn(a: str, b: str) -> float:  # signed turn from edge a into edge b, left positive [rad]
        d = _heading(shapes[b], at_end=False) - _heading(shapes[a], at_end=True)
        return (d + math.pi) % (2 * math.pi) - math.pi

    targets: dict[str, set[str]] = {}
    for c in data["connections"]:
        targets.setdefault(c["from"], set()).add(c["to"])
    keep = []
    for c in data["connections"]:
        branches = targets[c["from"]]
        if c["from_lane"] > 0 and len(branches) > 1:
            rightmost = min(branches, key=lambda b: turn(c["from"], b))
            if c["to"] == rightmost:
                continue  # the inner lane would cross the outer lane's path
        keep.append(c)
    return keep


def udssc_sources(geometry: Path | None = None) -> PlainNetwork:
    """Plain XML for the UDSSC network from the replica's JSON geometry."""
    data = json.loads((geometry or geometry_file()).read_text())
    nodes = [
        f'    <node id="{n["id"]}" x="{n["x"]:.3f}" y="{n["y"]:.3f}" type="{node_type(n["id"])}"/>'
        for n in data["nodes"]
    ]
    edges = []
    for e in data["edges"]:
        shape = e.get("shape")
        attr = f' shape="{fmt_points([tuple(p) for p in shape])}"' if shape else ""
        edges.append(
            f'    <edge id="{e["id"]}" from="{e["from"]}" to="{e["to"]}" '
            f'numLanes="{e["num_lanes"]}" speed="{UDSSC_SPEED_LIMIT_MPS}"{attr}/>'
        )
    cons = [
        f'    <connection from="{c["from"]}" to="{c["to"]}" fromLane="{c["from_lane"]}" '
        f'toLane="{c["to_lane"]}"/>'
        for c in non_crossing(data)
    ]
    return PlainNetwork(
        name="udssc",
        nodes_xml=wrap_xml("nodes", nodes),
        edges_xml=wrap_xml("edges", edges),
        connections_xml=wrap_xml("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "5"),
    )
