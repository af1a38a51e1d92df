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

from udssc_bench.sim.plain import (
    NetworkError,
    PlainNetwork,
    cached_build,
    fmt_points,
    networks_root,
    wrap_xml,
)

UDSSC_SPEED_LIMIT_MPS = 15.0

JUNCTION_CONTROLS: dict[str, tuple[str, tuple[str, ...]]] = {
    "allway": ("allway_stop", ()),
    "stop": ("priority_stop", ()),
    "priority": ("priority", ()),
    "signals": ("traffic_light", ("--tls.default-type", "static")),
    "actuated": ("traffic_light", ("--tls.default-type", "actuated")),
}
"""How the nine intersections and the lane-drop junctions are controlled → (SUMO node type,
netconvert options): ``allway`` all-way stops (first come, first served; the committed network);
``stop`` priority for the main road (netconvert's choice by lanes and angle) with stop signs on
the minor approaches; ``priority`` the same with yield instead of stop; ``signals`` fixed-time
traffic lights (netconvert's default programs, 90 s cycles); ``actuated`` SUMO's gap-actuated
programs on the same phases. Roundabouts and merges are priority junctions in every variant."""

CITY_LOOP: tuple[str, ...] = (
    "e_1", "e_7", "e_17", "e_28_b", "e_36", "e_93", "e_53", "e_64", "e_67", "e_71", "e_73",
    "e_75", "e_86", "e_59", "e_45", "e_43", "e_41", "e_50", "e_60", "e_69", "e_72", "e_68",
    "e_66", "e_63", "e_94", "e_52", "e_38", "e_88", "e_26", "e_2",
)  # fmt: skip
"""A fixed loop through the city (30 edges, ≈ 724 m): through both roundabouts, the lane drop
e_60 → e_69, the merges at n_m1 and twelve intersections; the shortest cycle over both roundabouts
and a lane drop (found by a search over the network's simple cycles)."""


def geometry_file() -> Path:
    """The committed copy of the replica's geometry."""
    return networks_root() / "udssc" / "minicity.json"


def node_type(node_id: str, junctions: str = "allway") -> str:
    """The ``junctions`` control (:data:`JUNCTION_CONTROLS`) at the nine intersections
    (``n_i*``) and the lane-drop junctions (``n_b*``); priority junctions (roundabouts, merges,
    shape points) elsewhere."""
    controlled = node_id.startswith(("n_i", "n_b"))
    return JUNCTION_CONTROLS[junctions][0] if controlled else "priority"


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


def udssc_sources(geometry: Path | None = None, junctions: str = "allway") -> PlainNetwork:
    """Plain XML for the UDSSC network from the replica's JSON geometry, with the intersections
    controlled as ``junctions`` says (:data:`JUNCTION_CONTROLS`)."""
    if junctions not in JUNCTION_CONTROLS:
        raise NetworkError(f"junctions={junctions!r}: choose one of {', '.join(JUNCTION_CONTROLS)}")
    data = json.loads((geometry or geometry_file()).read_text())
    nodes = [
        f'    <node id="{n["id"]}" x="{n["x"]:.3f}" y="{n["y"]:.3f}" '
        f'type="{node_type(n["id"], junctions)}"/>'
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
        name=network_name(junctions),
        nodes_xml=wrap_xml("nodes", nodes),
        edges_xml=wrap_xml("edges", edges),
        connections_xml=wrap_xml("connections", cons),
        options=(
            "--no-turnarounds",
            "true",
            "--junctions.corner-detail",
            "5",
            *JUNCTION_CONTROLS[junctions][1],
        ),
    )


def network_name(junctions: str = "allway") -> str:
    """The folder (and file stem) of the city's network with ``junctions`` control:
    ``udssc`` for all-way stops, ``udssc-<junctions>`` for the others."""
    return "udssc" if junctions == "allway" else f"udssc-{junctions}"


def udssc_net(junctions: str = "allway") -> Path:
    """The city's .net.xml with ``junctions`` control: the committed network where a registered
    env runs on it (``networks/<network_name>/``), else a cached build by the pinned netconvert."""
    name = network_name(junctions)
    committed = networks_root() / name / f"{name}.net.xml"
    if committed.exists():
        return committed
    return cached_build(udssc_sources(junctions=junctions))
