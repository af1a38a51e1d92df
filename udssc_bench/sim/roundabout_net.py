"""The UDSSC roundabout merge network (Jang et al., ICCPS 2019: ``UDSSCMergingScenario`` of
kjang96/flow-1, the ``roundabout`` branch), written from its geometry: a single-lane ring of
radius 15 m, entered from the north and from the west, each entry 55 m of approach plus a 15 m
merge; the ring has the right of way (priority junctions). Every edge is 8 m/s, the limits of
Jang's experiment (``examples/rllib/UDSSC_merge.py``: ring and outside 8 m/s; the scenario's
default for the outside, 15 m/s, is not what the paper's runs used). The ring runs
counter-clockwise through four nodes: ``a`` (south), ``b`` and ``c`` (north-east and north-west,
60° either side of north) and ``d`` (west). The north entry merges at ``c`` and its exit leaves at
``b``; the west entry merges at ``a`` and its exit leaves at ``d``.

``udssc-bench networks`` rewrites the plain XML in ``networks/roundabout/`` and rebuilds the net;
a test checks the committed net equals a fresh build.
"""

from __future__ import annotations

import math

from udssc_bench.sim.plain import PlainNetwork, wrap_xml

RING_RADIUS_M = 15.0
APPROACH_M = 55.0
MERGE_M = 15.0
RING_SPEED_MPS = 8.0
OUTSIDE_SPEED_MPS = 8.0
SHAPE_POINTS = 40
"""points along each ring edge's arc"""

NORTH: tuple[str, ...] = ("inflow_0", "merge_in_0", "left", "merge_out_1", "outflow_1")
"""the north entry's route (Jang's ``inflow_0``): a quarter of the ring, out to the west"""
WEST: tuple[str, ...] = ("inflow_1", "merge_in_1", "right", "top", "left", "merge_out_1",
                         "outflow_1")  # fmt: skip
"""the west entry's route (Jang's ``inflow_1``): three quarters of the ring, out to the west"""


def _arc(t0: float, t1: float) -> str:
    r = RING_RADIUS_M
    pts = (t0 + (t1 - t0) * k / (SHAPE_POINTS - 1) for k in range(SHAPE_POINTS))
    return " ".join(f"{r * math.cos(t):.2f},{r * math.sin(t):.2f}" for t in pts)


def roundabout_sources() -> PlainNetwork:
    """The roundabout merge's plain-XML sources (Jang's geometry at the ICCPS paper's sizes)."""
    r, x, m = RING_RADIUS_M, APPROACH_M, MERGE_M
    s3 = math.sqrt(3) / 2
    nodes = {
        "a": (0.0, -r),
        "b": (0.5 * r, s3 * r),
        "c": (-0.5 * r, s3 * r),
        "d": (-r, 0.0),
        "e": (0.0, r + m),
        "f": (0.0, r + m + x),
        "g": (-r - m, -1.1 * r),
        "h": (-r - m - x, -1.2 * r),
    }
    node_lines = [
        f'    <node id="{n}" x="{px:.3f}" y="{py:.3f}" type="priority"/>'
        for n, (px, py) in nodes.items()
    ]
    pi = math.pi
    ring = (  # id, from, to, arc (counter-clockwise)
        ("bottom", "d", "a", (-pi, -pi / 2)),
        ("right", "a", "b", (-pi / 2, pi / 3)),
        ("top", "b", "c", (pi / 3, 2 * pi / 3)),
        ("left", "c", "d", (2 * pi / 3, pi)),
    )
    outside = (
        ("inflow_0", "f", "e"),
        ("merge_in_0", "e", "c"),
        ("merge_out_0", "b", "e"),
        ("outflow_0", "e", "f"),
        ("inflow_1", "h", "g"),
        ("merge_in_1", "g", "a"),
        ("merge_out_1", "d", "g"),
        ("outflow_1", "g", "h"),
    )
    edge_lines = [
        f'    <edge id="{e}" from="{a}" to="{b}" priority="2" numLanes="1" '
        f'speed="{RING_SPEED_MPS}" shape="{_arc(*arc)}"/>'
        for e, a, b, arc in ring
    ] + [
        f'    <edge id="{e}" from="{a}" to="{b}" priority="1" numLanes="1" '
        f'speed="{OUTSIDE_SPEED_MPS}"/>'
        for e, a, b in outside
    ]
    pairs = (
        ("bottom", "right"), ("merge_in_1", "right"), ("right", "top"),
        ("right", "merge_out_0"), ("top", "left"), ("merge_in_0", "left"), ("left", "bottom"),
        ("left", "merge_out_1"), ("inflow_0", "merge_in_0"), ("merge_out_0", "outflow_0"),
        ("inflow_1", "merge_in_1"), ("merge_out_1", "outflow_1"),
    )  # fmt: skip
    cons = [f'    <connection from="{a}" to="{b}" fromLane="0" toLane="0"/>' for a, b in pairs]
    return PlainNetwork(
        name="roundabout",
        nodes_xml=wrap_xml("nodes", node_lines),
        edges_xml=wrap_xml("edges", edge_lines),
        connections_xml=wrap_xml("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "0"),
    )
