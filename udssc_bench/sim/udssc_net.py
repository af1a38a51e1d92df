"""The UDSSC network: the public MiniCity replica's geometry → SUMO plain XML.

Source: ``shared/reference/udssc_minicity.json`` (Flow project, ``flow/networks/minicity.py`` at
a511c41c, MIT licence), committed here as ``networks/udssc/minicity.json`` with its provenance.
45 nodes, 95 edges, two two-lane roundabouts, nine priority intersections, three lane drops.

Choices of udssc-v0 (versioned with the env):
- speed limit 15 m/s on every edge (the replica's 30 m/s is a highway speed in a small city);
- edge lengths follow the geometry: the replica's hand-set ``length_m`` overrides are not used,
  so a vehicle's drawn position and its speed agree;
- u-turns removed (``--no-turnarounds``); the replica's 29 explicit lane-to-lane links are kept.
"""

from __future__ import annotations

import json
from pathlib import Path

from udssc_bench.sim.networks import PlainNetwork, _fmt, _wrap, networks_root

UDSSC_SPEED_LIMIT_MPS = 15.0


def geometry_file() -> Path:
    """The committed copy of the replica's geometry."""
    return networks_root() / "udssc" / "minicity.json"


def udssc_sources(geometry: Path | None = None) -> PlainNetwork:
    """Plain XML for the UDSSC network from the replica's JSON geometry."""
    data = json.loads((geometry or geometry_file()).read_text())
    nodes = [
        f'    <node id="{n["id"]}" x="{n["x"]:.3f}" y="{n["y"]:.3f}" type="priority"/>'
        for n in data["nodes"]
    ]
    edges = []
    for e in data["edges"]:
        shape = e.get("shape")
        attr = f' shape="{_fmt([tuple(p) for p in shape])}"' if shape else ""
        edges.append(
            f'    <edge id="{e["id"]}" from="{e["from"]}" to="{e["to"]}" '
            f'numLanes="{e["num_lanes"]}" speed="{UDSSC_SPEED_LIMIT_MPS}"{attr}/>'
        )
    cons = [
        f'    <connection from="{c["from"]}" to="{c["to"]}" fromLane="{c["from_lane"]}" '
        f'toLane="{c["to_lane"]}"/>'
        for c in data["connections"]
    ]
    return PlainNetwork(
        name="udssc",
        nodes_xml=_wrap("nodes", nodes),
        edges_xml=_wrap("edges", edges),
        connections_xml=_wrap("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "5"),
    )
