"""The one SUMO boundary: libsumo lifecycle, per-step state reads into numpy arrays, speed commands.

libsumo runs one simulation per process and is not thread-safe. :class:`SumoSim` enforces that: a
second live simulation in the same process raises :class:`SumoBusyError` with the fix (one env per
process; use a process-based vector env). Nothing above this module imports libsumo.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# Speed modes (bit field, see SUMO's TraCI docs): bit 0 = regard safe speed (leader, junction foes),
# bits 3 + 4 = regard right of way and red lights. Bits 1/2 (accel/decel limits) stay off: the
# bounds of udssc_bench.drivers apply instead.
SPEED_MODE_FREE = 0
SPEED_MODE_SAFE = 25

_owner: object | None = None  # the SumoSim that holds this process's libsumo simulation


class SumoBusyError(RuntimeError):
    """Another simulation already runs in this process (libsumo allows one per process)."""


class SumoError(RuntimeError):
    """SUMO refused a command or the scene could not be set up."""


@dataclass(frozen=True)
class VehicleType:
    """A SUMO vehicle type. The car-following parameters only shape SUMO's safe-speed guard;
    the driving itself is the IDM computed in :mod:`udssc_bench.drivers`."""

    id: str
    length_m: float
    width_m: float
    min_gap_m: float
    max_speed_mps: float
    guard_decel_mps2: float
    color: tuple[int, int, int, int]


def native_idm_types(cfg, type_id: str) -> Path:
    """An additional file declaring ``type_id`` with SUMO's own IDM and the config's parameters
    (SUMO's IDM has no acceleration noise); cached by content in the temp folder."""
    import hashlib
    import tempfile

    xml = (
        "<additional>\n"
        f'  <vType id="{type_id}" carFollowModel="IDM" accel="{cfg.idm_a_mps2}" '
        f'decel="{cfg.idm_b_mps2}" tau="{cfg.idm_T_s}" minGap="{cfg.idm_s0_m}" '
        f'delta="{cfg.idm_delta}" maxSpeed="{min(cfg.idm_v0_mps, cfg.speed_limit_mps)}" '
        f'length="{cfg.vehicle_length_m}" width="{cfg.vehicle_width_m}" speedFactor="1" '
        f'speedDev="0" sigma="0" emergencyDecel="9" color="200,200,200"/>\n'
        "</additional>\n"
    )
    folder = Path(os.environ.get("UDSSC_BENCH_CACHE", Path(tempfile.gettempdir()) / "udssc_bench"))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"vtypes-{hashlib.sha1(xml.encode()).hexdigest()[:12]}.add.xml"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(xml)
        tmp.replace(path)
    return path


class SumoSim:
    """A libsumo simulation for one env. Create freely (it pickles); :meth:`start` launches SUMO."""

    def __init__(
        self, net_file: Path, step_length_s: float, additional: tuple[Path, ...] = ()
    ) -> None:
        self.net_file = Path(net_file)
        self.step_length_s = step_length_s
        self.additional = tuple(Path(p) for p in additional)
        self.running = False

    # Lifecycle ------------------------------------------------------------------------------
    def start(self, seed: int) -> None:
        """Start (or reload) SUMO on the net with an empty vehicle set, seeded with ``seed``."""
        global _owner
        import libsumo

        if _owner is not None and _owner is not self:
            raise SumoBusyError(
                "another udssc-bench env already runs SUMO in this process; libsumo allows one "
                "simulation per process. Close it first, or run each env in its own process "
                "(e.g. supersuit concat_vec_envs_v1(..., num_cpus=N) or the trainer's worker pool)."
            )
        args = [
            "-n", str(self.net_file),
            "--step-length", repr(self.step_length_s),
            "--seed", str(int(seed) % (2**31 - 1)),
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
            "--collision.action", "warn",
            "--collision.check-junctions", "true",
            "--collision.mingap-factor", "0",  # a collision is bodies touching, not a short gap
            "--time-to-teleport", "-1",  # never teleport: a jam stays a jam and is measured
            "--default.speeddev", "0",
            "--begin", "0",
        ]  # fmt: skip
        if self.additional:
            args += ["--additional-files", ",".join(str(p) for p in self.additional)]
        try:
            if self.running:
                libsumo.load(args)
            else:
                libsumo.start(["sumo", *args])
        except libsumo.TraCIException as exc:  # pragma: no cover - SUMO's own message
            raise SumoError(f"SUMO could not start on {self.net_file}: {exc}") from exc
        _owner = self
        self.running = True
        self._bind()

    def _bind(self) -> None:
        """Cache the hot-path calls. The SWIG module's functions skip libsumo's Python wrappers
        (half the cost per call); the public API is the fallback for other libsumo builds."""
        import libsumo

        raw = getattr(libsumo, "_libsumo", None)
        names = ("getSpeed", "setSpeed", "getLeader", "getDistance", "getPosition", "getAngle")
        for name in names:
            fn = getattr(raw, f"vehicle_{name}", None) if raw is not None else None
            setattr(self, f"_{name}", fn or getattr(libsumo.vehicle, name))
        self._step = getattr(raw, "simulation_step", None) or libsumo.simulationStep

    def close(self) -> None:
        """Stop SUMO; safe to call twice."""
        global _owner
        if self.running:
            import libsumo

            libsumo.close()
            self.running = False
        if _owner is self:
            _owner = None

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        state["running"] = False  # a copy in another process starts its own SUMO
        return state

    # Scene set-up ---------------------------------------------------------------------------
    def add_type(self, vt: VehicleType) -> None:
        """Declare a vehicle type (Krauss safe-speed guard, no dawdling, no speed deviation)."""
        import libsumo

        t = libsumo.vehicletype
        t.copy("DEFAULT_VEHTYPE", vt.id)
        t.setLength(vt.id, vt.length_m)
        t.setWidth(vt.id, vt.width_m)
        t.setMinGap(vt.id, vt.min_gap_m)
        t.setMaxSpeed(vt.id, vt.max_speed_mps)
        t.setDecel(vt.id, vt.guard_decel_mps2)
        t.setEmergencyDecel(vt.id, max(9.0, vt.guard_decel_mps2))
        t.setAccel(vt.id, 3.0)
        t.setTau(vt.id, 0.5)
        t.setImperfection(vt.id, 0.0)
        t.setSpeedDeviation(vt.id, 0.0)
        t.setColor(vt.id, vt.color)

    def add_route(self, route_id: str, edges: Sequence[str]) -> None:
        import libsumo

        libsumo.route.add(route_id, list(edges))

    def add_vehicle(
        self, vid: str, route_id: str, type_id: str, depart_pos_m: float, lane: int | None = None
    ) -> None:
        """Queue a vehicle at rest at ``depart_pos_m`` on its route's first edge (lane index
        ``lane``, or the first allowed lane)."""
        import libsumo

        libsumo.vehicle.add(
            vid, route_id, type_id, depart="now",
            departLane="first" if lane is None else str(lane),
            departPos=f"{depart_pos_m:.4f}", departSpeed="0",
        )  # fmt: skip

    def add_arrival(self, vid: str, route_id: str, type_id: str) -> None:
        """Queue a vehicle that enters at the start of its route's first edge, on the best lane,
        at the highest safe speed; SUMO inserts it as soon as there is room, and removes it at
        the end of its route's last edge."""
        import libsumo

        libsumo.vehicle.add(vid, route_id, type_id, depart="now", departLane="best",
                            departPos="base", departSpeed="max")  # fmt: skip

    def departed_ids(self) -> tuple[str, ...]:
        """Vehicles inserted in the last step."""
        import libsumo

        return tuple(libsumo.simulation.getDepartedIDList())

    def arrived_ids(self) -> tuple[str, ...]:
        """Vehicles that reached the end of their route (and left) in the last step."""
        import libsumo

        return tuple(libsumo.simulation.getArrivedIDList())

    def pending_ids(self) -> tuple[str, ...]:
        """Vehicles queued for insertion that SUMO has not found room for yet."""
        import libsumo

        return tuple(libsumo.simulation.getPendingVehicles())

    def distance_along(self, edge_a: str, pos_a: float, edge_b: str, pos_b: float) -> float:
        """Driving distance from a position to another [m] (internal junction lanes included)."""
        import libsumo

        return float(libsumo.simulation.getDistanceRoad(edge_a, pos_a, edge_b, pos_b, True))

    def edge_length(self, edge: str) -> float:
        import libsumo

        return float(libsumo.lane.getLength(f"{edge}_0"))

    def configure(self, vids: Sequence[str], speed_mode: int, lane_change_mode: int | None) -> None:
        """Set the speed mode (and optionally the lane-change mode) of vehicles."""
        import libsumo

        for vid in vids:
            libsumo.vehicle.setSpeedMode(vid, speed_mode)
            if lane_change_mode is not None:
                libsumo.vehicle.setLaneChangeMode(vid, lane_change_mode)

    def vehicle_ids(self) -> tuple[str, ...]:
        import libsumo

        return tuple(libsumo.vehicle.getIDList())

    # Per-step interface (hot path) ----------------------------------------------------------
    def step(self) -> None:
        """Advance SUMO by one step."""
        self._step(0.0)

    def speeds(self, vids: Sequence[str]) -> np.ndarray:
        """Current speeds [m/s], shape (N,)."""
        return np.fromiter(map(self._getSpeed, vids), float, len(vids))

    def odometers(self, vids: Sequence[str]) -> np.ndarray:
        """Distance each vehicle has driven since it was inserted [m], shape (N,)."""
        return np.fromiter(map(self._getDistance, vids), float, len(vids))

    def leaders(
        self, vids: Sequence[str], index: dict[str, int], lookahead_m: float, min_gap_m: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Leader index (−1: none within ``lookahead_m``) and bumper-to-bumper gap [m] (inf: none).

        SUMO reports the gap minus the follower's minGap; it is added back here.
        """
        get = self._getLeader
        n = len(vids)
        lead = np.full(n, -1, dtype=np.int64)
        gap = np.full(n, np.inf)
        for i, vid in enumerate(vids):
            res = get(vid, lookahead_m)
            if res and res[0] and res[1] <= lookahead_m:
                j = index.get(res[0], -1)
                if j >= 0:
                    lead[i] = j
                    gap[i] = res[1] + min_gap_m
        return lead, gap

    def set_speeds(self, vids: Sequence[str], speeds: np.ndarray) -> None:
        """Command the next speed of each vehicle [m/s] (reached within one step)."""
        set_speed = self._setSpeed
        for vid, v in zip(vids, speeds.tolist(), strict=True):
            set_speed(vid, v)

    def route_indices(self, vids: Sequence[str]) -> np.ndarray:
        """Index of each vehicle's current edge in its route, shape (N,)."""
        import libsumo

        return np.fromiter(map(libsumo.vehicle.getRouteIndex, vids), np.int64, len(vids))

    def release(self, vids: Sequence[str]) -> None:
        """Hand vehicles back to SUMO's own car-following model (for bare-SUMO baselines)."""
        import libsumo

        for vid in vids:
            libsumo.vehicle.setSpeed(vid, -1.0)
            libsumo.vehicle.setSpeedMode(vid, 31)

    def poses(self, vids: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """Front-bumper positions (N, 2) [m] and headings (N,) [rad, clockwise from north]."""
        pos = np.array(list(map(self._getPosition, vids)), dtype=float).reshape(-1, 2)
        ang = np.fromiter(map(self._getAngle, vids), float, len(vids))
        return pos, np.radians(ang)

    def lane_remaining(self, vids: Sequence[str]) -> np.ndarray:
        """Distance from each vehicle's front to the end of its lane (the next node) [m], (N,)."""
        import libsumo

        v = libsumo.vehicle
        return np.array([libsumo.lane.getLength(v.getLaneID(x)) - v.getLanePosition(x)
                         for x in vids], dtype=float)  # fmt: skip

    def junction_foes(self, vid: str, dist_m: float) -> list[tuple]:
        """SUMO's junction foes of ``vid`` within ``dist_m``: (foe id, ego dist, foe dist, ego exit
        dist, foe exit dist, ego lane, foe lane, ego must respond, foe must respond) [m]."""
        import libsumo

        return list(libsumo.vehicle.getJunctionFoes(vid, dist_m))

    def colliding(self) -> list[tuple[str, str, str]]:
        """Collisions of the last step as (collider, victim, type) triples; empty if none."""
        import libsumo

        if libsumo.simulation.getCollidingVehiclesNumber() == 0:
            return []
        return [(c.collider, c.victim, c.type) for c in libsumo.simulation.getCollisions()]

    def teleports(self) -> int:
        """Vehicles that started teleporting in the last step."""
        import libsumo

        return int(libsumo.simulation.getStartingTeleportNumber())
