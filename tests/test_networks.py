import math

import pytest
import sumolib

from udssc_bench.registry import networks
from udssc_bench.sim.networks import circle_net, circle_sources
from udssc_bench.sim.plain import build, networks_root, strip_metadata

SCENES = networks()  # every registered scene's committed network


def loop_length(net_file, loop):
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    total = 0.0
    for a, b in zip(loop, loop[1:] + loop[:1], strict=True):
        ea, eb = net.getEdge(a), net.getEdge(b)
        total += ea.getLanes()[0].getLength()
        for conn in ea.getConnections(eb):
            if conn.getViaLaneID():
                total += net.getLane(conn.getViaLaneID()).getLength()
    return total


@pytest.mark.parametrize("name", sorted(SCENES))
def test_committed_networks_match_their_sources(name, tmp_path):
    folder = networks_root() / name
    plain = SCENES[name]()
    for suffix, text in (
        ("nod", plain.nodes_xml),
        ("edg", plain.edges_xml),
        ("con", plain.connections_xml),
    ):
        assert (folder / f"{name}.{suffix}.xml").read_text() == text, f"stale {suffix}: rebuild"
    fresh = build(plain, tmp_path)
    committed = (folder / f"{name}.net.xml").read_text()
    assert strip_metadata(fresh.read_text()) == strip_metadata(committed), (
        "committed .net.xml differs from a fresh build: run `udssc-bench networks`"
    )


def test_circle_is_260_m_and_other_lengths_build():
    net, src = circle_net(260.0)
    assert loop_length(net, list(src.loop)) == pytest.approx(260.0, abs=0.01)
    net2, src2 = circle_net(230.0)
    assert net2 != net
    assert loop_length(net2, list(src2.loop)) == pytest.approx(230.0, abs=0.01)


def test_cross_is_the_seed_figure_eight():
    plain = SCENES["cross"]()
    net_file = networks_root() / "cross" / "cross.net.xml"
    assert loop_length(net_file, list(plain.loop)) == pytest.approx(
        4 * 30 + 3 * math.pi * 30, rel=0.02
    )
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    centre = net.getNode("centre")
    assert centre.getType() == "priority"
    assert net.getEdge("bottom_centre").getPriority() > net.getEdge("right_centre").getPriority()
    # exactly the two straight connections through the centre: no turns, no u-turns
    outgoing = {
        (c.getFrom().getID(), c.getTo().getID())
        for c in centre.getConnections()
        if not c.getFrom().getID().startswith(":")
    }
    assert outgoing == {("bottom_centre", "centre_top"), ("right_centre", "centre_left")}


def test_too_short_ring_is_refused():
    with pytest.raises(Exception, match="too short"):
        circle_sources(10.0)
