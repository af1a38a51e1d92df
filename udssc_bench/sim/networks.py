"""Road networks: plain-XML sources written from geometry, built with the pinned netconvert.

The committed networks live in ``networks/<scene>/`` (``<scene>.nod.xml``, ``.edg.xml``,
``.con.xml`` and the built ``<scene>.net.xml``). ``python -m udssc_bench.sim.networks`` (or
``udssc-bench networks``) rewrites the sources and rebuilds every net; a test checks that the
committed nets equal a fresh build. A Circle of non-default length is built on demand into a cache.
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import os
import re
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

DEFAULT_RING_LENGTH_M = 260.0
CROSS_RADIUS_M = 30.0
SPEED_LIMIT_MPS = 30.0


class NetworkError(RuntimeError):
    """A network could not be found or built."""


@dataclass(frozen=True)
class PlainNetwork:
    """SUMO plain-XML sources of one network, plus the netconvert options that build it."""

    name: str
    nodes_xml: str
    edges_xml: str
    connections_xml: str
    options: tuple[str, ...] = ()
    loop: tuple[str, ...] = ()
    """edge ids of the closed loop every vehicle drives (Circle, Cross); empty for a city"""


def networks_root() -> Path:
    """The folder holding the committed networks (repo checkout or installed wheel)."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "networks", here.parent / "networks"):
        if candidate.is_dir():
            return candidate
    raise NetworkError(f"no networks/ folder next to {here}: reinstall udssc-bench")


def netconvert_binary() -> str:
    """Path of the netconvert that ships with the pinned eclipse-sumo wheel."""
    import sumo  # the eclipse-sumo wheel; no system SUMO or SUMO_HOME needed

    path = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
    if not path.exists():
        raise NetworkError(f"netconvert not found at {path}: reinstall eclipse-sumo")
    return str(path)


# Geometry ---------------------------------------------------------------------------------------
def _fmt(points: Sequence[tuple[float, float]]) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in points)


def _arc(cx: float, cy: float, r: float, a0_deg: float, a1_deg: float, n: int):
    return [
        (
            cx + r * math.cos(math.radians(a0_deg + (a1_deg - a0_deg) * i / n)),
            cy + r * math.sin(math.radians(a0_deg + (a1_deg - a0_deg) * i / n)),
        )
        for i in range(n + 1)
    ]


def circle_sources(length_m: float = DEFAULT_RING_LENGTH_M) -> PlainNetwork:
    """A single-lane ring of ``length_m`` metres: four quarter-circle edges, counter-clockwise."""
    if not length_m >= 40.0:
        raise NetworkError(f"ring length {length_m} m is too short (need ≥ 40 m)")
    r = length_m / (2 * math.pi)
    nodes, edges = [], []
    for i in range(4):
        x, y = r * math.cos(i * math.pi / 2), r * math.sin(i * math.pi / 2)
        nodes.append(f'    <node id="n{i}" x="{x:.3f}" y="{y:.3f}" type="priority"/>')
        shape = _fmt(_arc(0.0, 0.0, r, 90 * i, 90 * (i + 1), 24))
        edges.append(
            f'    <edge id="ring{i}" from="n{i}" to="n{(i + 1) % 4}" numLanes="1" '
            f'speed="{SPEED_LIMIT_MPS}" spreadType="center" length="{length_m / 4:.4f}" '
            f'shape="{shape}"/>'
        )
    return PlainNetwork(
        name="circle",
        nodes_xml=_wrap("nodes", nodes),
        edges_xml=_wrap("edges", edges),
        connections_xml=_wrap("connections", []),
        options=("--no-internal-links", "true"),
        loop=tuple(f"ring{i}" for i in range(4)),
    )


def cross_sources(radius_m: float = CROSS_RADIUS_M) -> PlainNetwork:
    """The seed's figure eight: two 270° loops of radius r through one priority junction.

    North-south straights (priority 78) have right of way over east-west ones (priority 46).
    """
    r = radius_m
    pts = {"centre": (0, 0), "right": (r, 0), "top": (0, r), "left": (-r, 0), "bottom": (0, -r)}
    nodes = [
        f'    <node id="{k}" x="{x:.3f}" y="{y:.3f}" type="priority"/>' for k, (x, y) in pts.items()
    ]
    arc_tr = _fmt(_arc(r, r, r, 180, -90, 60))  # clockwise around (r, r): heading N → W
    arc_lb = _fmt(_arc(-r, -r, r, 90, 360, 60))  # counter-clockwise around (−r, −r): W → N
    spec = [
        ("bottom_centre", "bottom", "centre", 78, ""),
        ("centre_top", "centre", "top", 78, ""),
        ("top_right", "top", "right", 78, arc_tr),
        ("right_centre", "right", "centre", 46, ""),
        ("centre_left", "centre", "left", 46, ""),
        ("left_bottom", "left", "bottom", 46, arc_lb),
    ]
    edges = [
        f'    <edge id="{e}" from="{a}" to="{b}" numLanes="1" speed="{SPEED_LIMIT_MPS}" '
        f'priority="{p}" spreadType="center"' + (f' shape="{s}"' if s else "") + "/>"
        for e, a, b, p, s in spec
    ]
    loop = [e for e, *_ in spec]
    cons = [
        f'    <connection from="{a}" to="{b}" fromLane="0" toLane="0"/>'
        for a, b in zip(loop, loop[1:] + loop[:1], strict=True)
    ]
    return PlainNetwork(
        name="cross",
        nodes_xml=_wrap("nodes", nodes),
        edges_xml=_wrap("edges", edges),
        connections_xml=_wrap("connections", cons),
        options=("--no-turnarounds", "true", "--junctions.corner-detail", "0"),
        loop=tuple(loop),
    )


def _wrap(tag: str, lines: list[str]) -> str:
    return f"<{tag}>\n" + "".join(line + "\n" for line in lines) + f"</{tag}>\n"


# Building ---------------------------------------------------------------------------------------
def write_sources(net: PlainNetwork, folder: Path) -> dict[str, Path]:
    """Write the plain XML files of ``net`` into ``folder``; returns their paths by kind."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = {
        "nodes": folder / f"{net.name}.nod.xml",
        "edges": folder / f"{net.name}.edg.xml",
        "connections": folder / f"{net.name}.con.xml",
    }
    paths["nodes"].write_text(net.nodes_xml)
    paths["edges"].write_text(net.edges_xml)
    paths["connections"].write_text(net.connections_xml)
    return paths


def build(net: PlainNetwork, folder: Path) -> Path:
    """Write the sources of ``net`` into ``folder``, run netconvert; returns the .net.xml path."""
    src = write_sources(net, folder)
    out = folder / f"{net.name}.net.xml"
    fresh = folder / f"{net.name}.net.xml.new"
    cmd = [
        netconvert_binary(),
        "--node-files", src["nodes"].name,
        "--edge-files", src["edges"].name,
        "--connection-files", src["connections"].name,
        "--output-file", fresh.name,
        "--offset.disable-normalization", "true",
        "--no-warnings", "true",
        *net.options,
    ]  # fmt: skip
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, check=False)
    if proc.returncode != 0 or not fresh.exists():
        raise NetworkError(f"netconvert failed for {net.name}:\n{proc.stdout}\n{proc.stderr}")
    if out.exists() and strip_metadata(out.read_text()) == strip_metadata(fresh.read_text()):
        fresh.unlink()  # same network: keep the file (and its date stamp) as it is
    else:
        fresh.replace(out)
    return out


def strip_metadata(net_xml: str) -> str:
    """A .net.xml without its comments (netconvert writes date, paths and version there)."""
    return re.sub(r"<!--.*?-->", "", net_xml, flags=re.S).strip()


def _udssc() -> PlainNetwork:
    from udssc_bench.sim.udssc_net import udssc_sources

    return udssc_sources()


SCENES: dict[str, Callable[[], PlainNetwork]] = {
    "circle": circle_sources,
    "cross": cross_sources,
    "udssc": _udssc,
}


def rebuild_all(root: Path | None = None) -> list[Path]:
    """Rewrite and rebuild every committed network; returns the .net.xml paths."""
    root = root or networks_root()
    return [build(make(), root / name) for name, make in SCENES.items()]


def circle_net(length_m: float) -> tuple[Path, PlainNetwork]:
    """The Circle net of ``length_m``: the committed one for the default, else a cached build."""
    sources = circle_sources(length_m)
    if abs(length_m - DEFAULT_RING_LENGTH_M) < 1e-9:
        return networks_root() / "circle" / "circle.net.xml", sources
    key = hashlib.sha1(sources.edges_xml.encode()).hexdigest()[:12]
    cache = Path(os.environ.get("UDSSC_BENCH_CACHE", Path(tempfile.gettempdir()) / "udssc_bench"))
    folder = cache / f"circle-{key}"
    out = folder / "circle.net.xml"
    if not out.exists():
        tmp = Path(tempfile.mkdtemp(prefix="circle-", dir=cache if cache.exists() else None))
        build(sources, tmp)
        folder.parent.mkdir(parents=True, exist_ok=True)
        with contextlib.suppress(OSError):  # another worker built it first
            tmp.rename(folder)  # atomic: parallel workers may race to build the same ring
    return out, sources


def main() -> None:
    """Rebuild the committed networks (``python -m udssc_bench.sim.networks``)."""
    for path in rebuild_all():
        print(f"built {path}")


if __name__ == "__main__":
    main()
