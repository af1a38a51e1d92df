"""The bottleneck network (Flow's ``BottleneckNetwork``, the bottleneck0–1 benchmarks at
scaling n = 1), written from geometry: a straight road of 100, 310 and 140 m with 4 lanes, then
280 m with 2 lanes, then 155 m with 1 lane, 23 m/s; each lane drop is a zipper merge (SUMO's
``zipper`` junctions, as Flow's).

``udssc-bench networks`` rewrites the plain XML in ``networks/bottleneck/`` and rebuilds the
net; a test checks the committed net equals a fresh build.
"""

from __future__ import annotations

from udssc_bench.sim.plain import PlainNetwork, wrap_xml

SPEED_LIMIT_MPS = 23.0
SECTIONS: tuple[tuple[str, float, int], ...] = (
    ("1", 100.0, 4),
    ("2", 310.0, 4),
    ("3", 140.0, 4),
    ("4", 280.0, 2),
    ("5", 155.0, 1),
)
"""(edge id, length [m], lanes) in driving order (Flow's edge ids and sizes at n = 1)"""
ROUTE: tuple[str, ...] = tuple(e for e, _, _ in SECTIONS)
"""every vehicle's route: the whole road"""
ZIPPERS_M: tuple[float, ...] = (550.0, 830.0)
"""where the lane drops are, from the road's start [m] (the pictures mark them)"""


def bottleneck_sources() -> PlainNetwork:
    """The bottleneck's plain-XML sources (Flow's geometry at n = 1)."""
    xs = [0.0]
    for _, length, _ in SECTIONS:
        xs.append(xs[-1] + length)
    node_lines = []
    for k, x in enumerate(xs):
        kind = "zipper" if x in ZIPPERS_M else "priority"
        node_lines.append(f'    <node id="n{k}" x="{x:.3f}" y="0.000" type="{kind}"/>')
    edge_lines = [
        f'    <edge id="{e}" from="n{k}" to="n{k + 1}" priority="1" numLanes="{lanes}" '
        f'speed="{SPEED_LIMIT_MPS}"/>'
        for k, (e, _, lanes) in enumerate(SECTIONS)
    ]
    cons = []
    for (a, _, n_in), (b, _, n_out) in zip(SECTIONS, SECTIONS[1:], strict=False):
        for lane in range(n_in):  # a lane drop: each pair of lanes zips into one
            to = lane * n_out // n_in
            cons.append(f'    <connection from="{a}" to="{b}" fromLane="{lane}" toLane="{to}"/>')
    return PlainNetwork(
        name="bottleneck",
        nodes_xml=wrap_xml("nodes", node_lines),
        edges_xml=wrap_xml("edges", edge_lines),
        connections_xml=wrap_xml("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "0"),
    )
