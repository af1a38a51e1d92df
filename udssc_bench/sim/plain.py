"""SUMO plain-XML networks: the sources of one network, and their build with the pinned
netconvert. The committed networks live in ``networks/<name>/`` (``<name>.nod.xml``, ``.edg.xml``,
``.con.xml`` and the built ``<name>.net.xml``); each scene class names its own
(``TrafficEnv.network_sources``), and ``udssc-bench networks`` rebuilds every registered one.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import subprocess
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path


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
def fmt_points(points: Sequence[tuple[float, float]]) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in points)


def wrap_xml(tag: str, lines: list[str]) -> str:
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


def rebuild(
    scenes: Mapping[str, Callable[[], PlainNetwork]], root: Path | None = None
) -> list[Path]:
    """Rewrite and rebuild the networks ``name → sources()``; returns the .net.xml paths."""
    root = root or networks_root()
    return [build(make(), root / name) for name, make in scenes.items()]


def cached_build(net: PlainNetwork) -> Path:
    """The .net.xml of ``net`` built once into a cache folder keyed by its sources (for variants
    of a committed network: a ring of another length, the city with other junctions).

    ``UDSSC_BENCH_CACHE`` names the cache (default: the system's temporary folder); parallel
    workers may race to build the same network, and the first rename wins.
    """
    key = hashlib.sha1(
        "\0".join((net.nodes_xml, net.edges_xml, net.connections_xml, *net.options)).encode()
    ).hexdigest()[:12]
    cache = Path(os.environ.get("UDSSC_BENCH_CACHE", Path(tempfile.gettempdir()) / "udssc_bench"))
    folder = cache / f"{net.name}-{key}"
    out = folder / f"{net.name}.net.xml"
    if not out.exists():
        cache.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f"{net.name}-", dir=cache))
        build(net, tmp)
        with contextlib.suppress(OSError):  # another worker built it first
            tmp.rename(folder)
    return out
