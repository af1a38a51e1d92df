"""The on-ramp merge network (Flow's ``MergeNetwork``, the merge0–2 benchmarks), written from
geometry: a single-lane highway with 100 m of inflow edge, 500 m before the merge and 100 m after
it, and a single-lane ramp of 100 m of inflow plus 100 m at 45° joining it, both at 30 m/s; the
merge is a priority junction where the highway has the right of way.

``udssc-bench networks`` rewrites the plain XML in ``networks/merge/`` and rebuilds the net; a
test checks the committed net equals a fresh build.
"""

from __future__ import annotations

import math

from udssc_bench.sim.plain import PlainNetwork, wrap_xml

INFLOW_EDGE_M = 100.0
PRE_MERGE_M = 500.0
POST_MERGE_M = 100.0
MERGE_M = 100.0
MERGE_ANGLE_RAD = math.pi / 4
SPEED_LIMIT_MPS = 30.0

HIGHWAY: tuple[str, ...] = ("inflow_highway", "left", "center")
"""the highway's edges in driving order (the route of every highway vehicle)"""
RAMP: tuple[str, ...] = ("inflow_merge", "bottom", "center")
"""the ramp's edges in driving order"""


def merge_sources() -> PlainNetwork:
    """The merge's plain-XML sources (Flow's default geometry)."""
    c, s = math.cos(MERGE_ANGLE_RAD), math.sin(MERGE_ANGLE_RAD)
    ramp_m = MERGE_M + INFLOW_EDGE_M
    nodes = {
        "inflow_highway": (-INFLOW_EDGE_M, 0.0),
        "left": (0.0, 0.0),
        "center": (PRE_MERGE_M, 0.0),
        "right": (PRE_MERGE_M + POST_MERGE_M, 0.0),
        "inflow_merge": (PRE_MERGE_M - ramp_m * c, -ramp_m * s),
        "bottom": (PRE_MERGE_M - MERGE_M * c, -MERGE_M * s),
    }
    node_lines = [
        f'    <node id="{n}" x="{x:.3f}" y="{y:.3f}" type="priority"/>'
        for n, (x, y) in nodes.items()
    ]
    edges = (  # id, from, to, priority (the highway's is higher: it keeps the right of way)
        ("inflow_highway", "inflow_highway", "left", 2),
        ("left", "left", "center", 2),
        ("center", "center", "right", 2),
        ("inflow_merge", "inflow_merge", "bottom", 1),
        ("bottom", "bottom", "center", 1),
    )
    edge_lines = [
        f'    <edge id="{e}" from="{a}" to="{b}" priority="{p}" numLanes="1" '
        f'speed="{SPEED_LIMIT_MPS}" spreadType="center"/>'
        for e, a, b, p in edges
    ]
    cons = [
        '    <connection from="inflow_highway" to="left" fromLane="0" toLane="0"/>',
        '    <connection from="left" to="center" fromLane="0" toLane="0"/>',
        '    <connection from="inflow_merge" to="bottom" fromLane="0" toLane="0"/>',
        '    <connection from="bottom" to="center" fromLane="0" toLane="0"/>',
    ]
    return PlainNetwork(
        name="merge",
        nodes_xml=wrap_xml("nodes", node_lines),
        edges_xml=wrap_xml("edges", edge_lines),
        connections_xml=wrap_xml("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "0"),
    )
