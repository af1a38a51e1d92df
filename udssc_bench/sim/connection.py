"""The one SUMO boundary: lifecycle, per-step state reads into numpy arrays, speed commands.

libsumo runs SUMO inside this process, fast, but only one simulation per process (and it is not
thread-safe). TraCI runs each simulation in a SUMO process of its own and talks to it over a
socket: any number per process, at a cost per call. :class:`SumoSim` takes libsumo for the first
live simulation of a process and TraCI for further concurrent ones (``backend="auto"``), or the
backend asked for; ``backend="libsumo"`` with libsumo taken raises :class:`SumoBusyError` with
the fix. Nothing above this module imports libsumo or traci.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import chain
from pathlib import Path

import numpy as np

# Speed modes (bit field, see SUMO's TraCI docs): bit 0 = regard safe speed (leader, junction foes),
# bits 3 + 4 = regard right of way and red lights. Bits 1/2 (accel/decel limits) stay off: the
# bounds of udssc_bench.drivers apply instead.
SPEED_MODE_FREE = 0
SPEED_MODE_SAFE = 25

_owner: object | None = None  # the SumoSim that holds this process's libsumo simulation
_traci_warned = False
BACKENDS = ("auto", "libsumo", "traci")


def _warn_traci_once() -> None:
    global _traci_warned
    if not _traci_warned:
        import warnings

        warnings.warn(
            "a second live udssc-bench env in this process runs SUMO through TraCI (a SUMO process "
            "of its own, slower per call than libsumo; the episodes are the same). One env per "
            "process keeps libsumo: close the first env, or run envs in their own processes.",
            RuntimeWarning,
            stacklevel=4,
        )
        _traci_warned = True


def _sumo_binary() -> str:
    """The sumo binary of the pinned eclipse-sumo wheel (for TraCI)."""
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / "sumo")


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


SUMO_MODELS = {"idm": "IDM", "krauss": "Krauss", "eidm": "EIDM"}
"""``human_model`` → SUMO's carFollowModel name"""


def native_idm_types(cfg, type_id: str) -> Path:
    """An additional file declaring ``type_id`` with SUMO's car-following model
    ``cfg.human_model`` (default its IDM) and the config's parameters (a, b, T, s₀, v₀; δ for the
    IDM family; no driver imperfection ``sigma``: the env adds its own noise); cached by content
    in the temp folder."""
    import hashlib
    import tempfile

    model = SUMO_MODELS[getattr(cfg, "human_model", "idm")]
    delta = f'delta="{cfg.idm_delta}" ' if model in ("IDM", "EIDM") else ""
    xml = (
        "<additional>\n"
        f'  <vType id="{type_id}" carFollowModel="{model}" accel="{cfg.idm_a_mps2}" '
        f'decel="{cfg.idm_b_mps2}" tau="{cfg.idm_T_s}" minGap="{cfg.idm_s0_m}" '
        f'{delta}maxSpeed="{min(cfg.idm_v0_mps, cfg.speed_limit_mps)}" '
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


# traci.constants.VAR_SPEED. Only speeds: every subscribed variable is decoded in Python at
# every step (with positions and angles too, Circle on TraCI ran 4x slower, bare steps included).
_VAR_SPEED = 0x40
_SUBSCRIBED = (_VAR_SPEED,)


class SumoSim:
    """A SUMO simulation for one env. Create freely (it pickles); :meth:`start` launches SUMO.

    ``backend``: "libsumo" (in-process, fastest; one simulation per process), "traci" (a SUMO
    process of its own, driven over a socket; any number per process, slower per call) or "auto"
    (libsumo when this process has none running, else TraCI, with a one-time warning). Both run
    the same SUMO: the same seed and commands give the same episode, bit for bit.
    """

    def __init__(
        self,
        net_file: Path,
        step_length_s: float,
        additional: tuple[Path, ...] = (),
        backend: str = "auto",
    ) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"backend={backend!r}: choose one of {', '.join(BACKENDS)}")
        self.net_file = Path(net_file)
        self.step_length_s = step_length_s
        self.additional = tuple(Path(p) for p in additional)
        self.backend = backend
        self._exit_edges: dict[str, str] = {}  # internal lane → the edge it leads onto
        self.running = False
        self.api = None  # the libsumo module or a TraCI connection, while running
        self.using: str | None = None  # the backend of the running simulation

    # Lifecycle ------------------------------------------------------------------------------
    def start(self, seed: int) -> None:
        """Start (or reload) SUMO on the net with an empty vehicle set, seeded with ``seed``."""
        global _owner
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
        if self.running:
            self._guarded(lambda: self.api.load(args))
        else:
            self.using = self._choose()
            self._guarded(lambda: self._launch(args))
            if self.using == "libsumo":
                _owner = self
        self.running = True
        self._bind()

    def _choose(self) -> str:
        libsumo_free = _owner is None or _owner is self
        if self.backend == "traci" or (self.backend == "auto" and not libsumo_free):
            if self.backend == "auto":
                _warn_traci_once()
            return "traci"
        if not libsumo_free:
            raise SumoBusyError(
                "another udssc-bench env already runs SUMO through libsumo in this process, "
                "which allows one simulation per process. Close it first, use backend='auto' or "
                "'traci' (a SUMO process per env, slower), or run each env in its own process "
                "(e.g. supersuit concat_vec_envs_v1(..., num_cpus=N) or the trainer's worker pool)."
            )
        return "libsumo"

    def _launch(self, args: list[str]) -> None:
        if self.using == "libsumo":
            import libsumo

            libsumo.start(["sumo", *args])
            self.api = libsumo
            return
        import contextlib
        import io
        import subprocess

        import traci
        from sumolib.miscutils import getFreeSocketPort

        port = getFreeSocketPort()
        proc = subprocess.Popen(
            [_sumo_binary(), "--remote-port", str(port), *args], stdout=subprocess.DEVNULL
        )
        with contextlib.redirect_stdout(io.StringIO()):  # traci prints every retry
            self.api = traci.connect(port=port, proc=proc, numRetries=400, waitBetweenRetries=0.025)

    def _guarded(self, call) -> None:
        import libsumo
        import traci

        try:
            call()
        except (
            libsumo.TraCIException,
            traci.exceptions.TraCIException,
            traci.exceptions.FatalTraCIError,
        ) as exc:
            raise SumoError(f"SUMO could not start on {self.net_file}: {exc}") from exc

    def _bind(self) -> None:
        """Cache the hot-path calls. With libsumo, the SWIG module's functions skip libsumo's
        Python wrappers (half the cost per call); the public API is the fallback."""
        api = self.api
        raw = getattr(api, "_libsumo", None) if self.using == "libsumo" else None
        names = (
            "getSpeed",
            "setSpeed",
            "getLeader",
            "getDistance",
            "getPosition",
            "getAngle",
            "setPreviousSpeed",
            "getFuelConsumption",
        )
        for name in names:
            fn = getattr(raw, f"vehicle_{name}", None) if raw is not None else None
            setattr(self, f"_{name}", fn or getattr(api.vehicle, name))
        self._step = getattr(raw, "simulation_step", None) or api.simulationStep
        for name in ("getStartingTeleportNumber", "getCollidingVehiclesNumber"):
            fn = getattr(raw, f"simulation_{name}", None) if raw is not None else None
            setattr(self, f"_{name}", fn or getattr(api.simulation, name))
        # TraCI: a socket round trip per call, so speeds come by subscription (SUMO sends them
        # with every step's answer); libsumo's direct calls are cheaper than that.
        self._subscribed: set[str] = set()
        self._results = None if raw is not None else api.vehicle.getAllSubscriptionResults
        self._fresh = False  # the subscribed speeds are those of the last step

    def close(self) -> None:
        """Stop SUMO; safe to call twice."""
        global _owner
        if self.running:
            self.api.close()
            self.running = False
        self.api = None
        if _owner is self:
            _owner = None

    def __getstate__(self) -> dict:
        state = {k: v for k, v in self.__dict__.items() if not k.startswith("_")}
        state.update(running=False, api=None, using=None)  # a copy starts its own SUMO
        return state

    # Scene set-up ---------------------------------------------------------------------------
    def add_type(self, vt: VehicleType) -> None:
        """Declare a vehicle type (Krauss safe-speed guard, no dawdling, no speed deviation)."""
        api = self.api
        t = api.vehicletype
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
        api = self.api
        api.route.add(route_id, list(edges))

    def add_vehicle(
        self, vid: str, route_id: str, type_id: str, depart_pos_m: float, lane: int | None = None
    ) -> None:
        """Queue a vehicle at rest at ``depart_pos_m`` on its route's first edge (lane index
        ``lane``, or the first allowed lane)."""
        api = self.api
        api.vehicle.add(
            vid,
            route_id,
            type_id,
            depart="now",
            departLane="first" if lane is None else str(lane),
            departPos=f"{depart_pos_m:.4f}",
            departSpeed="0",
        )

    def add_arrival(self, vid: str, route_id: str, type_id: str, depart_speed: str = "max") -> None:
        """Queue a vehicle that enters at the start of its route's first edge, on the best lane,
        at ``depart_speed`` (SUMO's ``departSpeed``: "max", the highest safe speed, or a speed
        [m/s] it is inserted at once that is safe); SUMO inserts it as soon as there is room,
        and removes it at the end of its route's last edge."""
        api = self.api
        api.vehicle.add(
            vid,
            route_id,
            type_id,
            depart="now",
            departLane="best",
            departPos="base",
            departSpeed=depart_speed,
        )

    def departed_ids(self) -> tuple[str, ...]:
        """Vehicles inserted in the last step."""
        api = self.api
        return tuple(api.simulation.getDepartedIDList())

    def arrived_ids(self) -> tuple[str, ...]:
        """Vehicles that reached the end of their route (and left) in the last step."""
        api = self.api
        return tuple(api.simulation.getArrivedIDList())

    def pending_ids(self) -> tuple[str, ...]:
        """Vehicles queued for insertion that SUMO has not found room for yet."""
        api = self.api
        return tuple(api.simulation.getPendingVehicles())

    def distance_along(self, edge_a: str, pos_a: float, edge_b: str, pos_b: float) -> float:
        """Driving distance from a position to another [m] (internal junction lanes included)."""
        api = self.api
        return float(api.simulation.getDistanceRoad(edge_a, pos_a, edge_b, pos_b, True))

    def edge_length(self, edge: str) -> float:
        api = self.api
        return float(api.lane.getLength(f"{edge}_0"))

    def configure(self, vids: Sequence[str], speed_mode: int, lane_change_mode: int | None) -> None:
        """Set the speed mode (and optionally the lane-change mode) of vehicles."""
        api = self.api
        for vid in vids:
            api.vehicle.setSpeedMode(vid, speed_mode)
            if lane_change_mode is not None:
                api.vehicle.setLaneChangeMode(vid, lane_change_mode)

    def set_lane_change_modes(self, vids: Sequence[str], mode: int) -> None:
        """Set SUMO's lane-change mode of vehicles (0: no change of their own; 1621: SUMO's
        default)."""
        put = self.api.vehicle.setLaneChangeMode
        for vid in vids:
            put(vid, mode)

    def set_drivers(
        self,
        vids: Sequence[str],
        min_gap_m: np.ndarray,
        car_following: dict[str, np.ndarray] | None = None,
    ) -> None:
        """Per-vehicle driver parameters (SUMO gives each vehicle a type of its own): the
        minimum gap [m] of its safe-speed guard, and for vehicles on SUMO's own car following
        ``car_following`` = {"tau": T [s], "accel": a, "decel": b [m/s²], "max_speed": v₀ [m/s]}
        (arrays aligned with ``vids``)."""
        v = self.api.vehicle
        cf = car_following or {}
        for k, vid in enumerate(vids):
            v.setMinGap(vid, float(min_gap_m[k]))
            if cf:
                v.setTau(vid, float(cf["tau"][k]))
                v.setAccel(vid, float(cf["accel"][k]))
                v.setDecel(vid, float(cf["decel"][k]))
                v.setMaxSpeed(vid, float(cf["max_speed"][k]))

    def vehicle_ids(self) -> tuple[str, ...]:
        api = self.api
        return tuple(api.vehicle.getIDList())

    # Per-step interface (hot path) ----------------------------------------------------------
    def step(self) -> None:
        """Advance SUMO by one step."""
        self._step(0.0)
        self._fresh = True

    def speeds(self, vids: Sequence[str]) -> np.ndarray:
        """Current speeds [m/s], shape (N,)."""
        results = None if self._results is None else self._subscriptions(vids)  # libsumo: None
        if results is None:
            return np.fromiter(map(self._getSpeed, vids), float, len(vids))
        return np.fromiter((results[v][_VAR_SPEED] for v in vids), float, len(vids))

    def fuel_rates(self, vids: Sequence[str]) -> np.ndarray:
        """Each vehicle's fuel consumption in the last step by SUMO's emission model (its default
        emission class, HBEFA-based) [mg/s], shape (N,)."""
        return np.fromiter(map(self._getFuelConsumption, vids), float, len(vids))

    def _subscriptions(self, vids: Sequence[str]) -> dict | None:
        """TraCI only, while fresh: every vehicle's subscribed speed as SUMO sent it with the
        last step (subscribing vehicles seen for the first time)."""
        if not self._fresh:
            return None
        new = [v for v in vids if v not in self._subscribed]
        for vid in new:
            self.api.vehicle.subscribe(vid, _SUBSCRIBED)
        self._subscribed.update(new)
        return self._results()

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

    def route_gap(self, vid: str, lookahead_m: float, min_gap_m: float) -> float:
        """``vid``'s bumper-to-bumper gap [m] to its leader (inf: none within ``lookahead_m``),
        measured along its route where SUMO's leader search reports exactly zero: with the
        leader just onto the next lane it reports zero for any gap under the follower's
        minGap (0.44 m reported as 2.0 m on the bottleneck)."""
        veh = self.api.vehicle
        res = veh.getLeader(vid, lookahead_m)
        if not res or not res[0] or res[1] > lookahead_m:
            return float("inf")
        if res[1] != 0.0:
            return res[1] + min_gap_m
        d = veh.getDrivingDistance(vid, veh.getRoadID(res[0]), veh.getLanePosition(res[0]))
        return d - veh.getLength(res[0]) if d >= 0.0 else min_gap_m

    def leader_chain(
        self, vid: str, reach_m: float, max_vehicles: int, min_gap_m: float, length_m: float
    ) -> list[tuple[str, float]]:
        """The vehicles ahead of ``vid`` along its route, nearest first: (id, distance from
        ``vid``'s front bumper to that vehicle's rear bumper [m]), within ``reach_m`` and at most
        ``max_vehicles`` (every vehicle ``length_m`` long; SUMO's gaps exclude ``min_gap_m``).
        For privileged reference controllers."""
        out, cur, dist = [], vid, 0.0
        get = self._getLeader
        while len(out) < max_vehicles and dist < reach_m:
            res = get(cur, reach_m - dist)
            if not res or not res[0]:
                break
            dist += res[1] + min_gap_m
            if dist > reach_m:
                break
            out.append((res[0], dist))
            dist += length_m
            cur = res[0]
        return out

    def set_speeds(self, vids: Sequence[str], speeds: np.ndarray) -> None:
        """Command the next speed of each vehicle [m/s] (reached within one step)."""
        if len(vids) != len(speeds):
            raise ValueError(f"{len(vids)} vehicles but {len(speeds)} speeds")
        for _ in map(self._setSpeed, vids, speeds.tolist()):  # map: no Python frame per call
            pass

    def road_ids(self, vids: Sequence[str]) -> list[str]:
        """The edge (or internal junction lane, ':…') each vehicle is on."""
        get = self.api.vehicle.getRoadID
        return [get(v) for v in vids]

    def set_previous_speeds(self, vids: Sequence[str], speeds: np.ndarray) -> None:
        """Overwrite the speeds SUMO computed in the last step [m/s]; its own car following
        continues from them."""
        put = self._setPreviousSpeed
        for vid, v in zip(vids, speeds.tolist(), strict=True):
            put(vid, v)
        self._fresh = False  # until the next step, ask SUMO directly

    def route_indices(self, vids: Sequence[str]) -> np.ndarray:
        """Index of each vehicle's current edge in its route, shape (N,)."""
        api = self.api
        return np.fromiter(map(api.vehicle.getRouteIndex, vids), np.int64, len(vids))

    def release(self, vids: Sequence[str], type_id: str | None = None) -> None:
        """Hand vehicles back to SUMO's own car-following model (for bare-SUMO baselines);
        ``type_id``: give them that vehicle type too (every vehicle then drives alike)."""
        api = self.api
        for vid in vids:
            api.vehicle.setSpeed(vid, -1.0)
            api.vehicle.setSpeedMode(vid, 31)
            if type_id is not None and api.vehicle.getTypeID(vid) != type_id:
                api.vehicle.setType(vid, type_id)
            if vid in self._subscribed:  # bare steps carry no subscription either
                api.vehicle.unsubscribe(vid)
        self._subscribed.difference_update(vids)

    def poses(self, vids: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """Front-bumper positions (N, 2) [m] and headings (N,) [rad, clockwise from north]."""
        return self.positions(vids), self.headings(vids)

    def positions(self, vids: Sequence[str]) -> np.ndarray:
        """Front-bumper positions (N, 2) [m]."""
        n = len(vids)
        return np.fromiter(chain.from_iterable(map(self._getPosition, vids)), float, 2 * n).reshape(
            n, 2
        )

    def headings(self, vids: Sequence[str]) -> np.ndarray:
        """Headings (N,) [rad, clockwise from north]."""
        return np.radians(np.fromiter(map(self._getAngle, vids), float, len(vids)))

    def lane_positions(self, vids: Sequence[str]) -> np.ndarray:
        """Each vehicle's front-bumper distance from the start of its lane [m], (N,)."""
        get = self.api.vehicle.getLanePosition
        return np.fromiter(map(get, vids), float, len(vids))

    def lane_remaining(self, vids: Sequence[str]) -> np.ndarray:
        """Distance from each vehicle's front to the end of its lane (the next node) [m], (N,)."""
        api = self.api
        v = api.vehicle
        return np.array(
            [api.lane.getLength(v.getLaneID(x)) - v.getLanePosition(x) for x in vids], dtype=float
        )

    def junction_foes(self, vid: str, dist_m: float) -> list[tuple]:
        """SUMO's junction foes of ``vid`` within ``dist_m``: (foe id, ego dist, foe dist, ego exit
        dist, foe exit dist, ego lane, foe lane, ego must respond, foe must respond) [m]."""
        api = self.api
        return list(api.vehicle.getJunctionFoes(vid, dist_m))

    def exit_edge(self, lane: str) -> str:
        """The edge that internal junction lane ``lane`` leads onto (its one link's target)."""
        cache = self._exit_edges
        if lane not in cache:
            api = self.api
            cache[lane] = api.lane.getEdgeID(api.lane.getLinks(lane)[0][0])
        return cache[lane]

    def distance_to_edge(self, vid: str, edge: str) -> float:
        """The driving distance [m] from ``vid``'s front to the start of ``edge`` along its route;
        on ``edge``, minus the front's distance from its start; nan where ``edge`` is neither
        ahead on its route nor under it."""
        veh = self.api.vehicle
        if veh.getRoadID(vid) == edge:
            return -veh.getLanePosition(vid)
        d = veh.getDrivingDistance(vid, edge, 0.0)
        return d if d >= 0.0 else float("nan")

    def colliding(self) -> list[tuple[str, str, str]]:
        """Collisions of the last step as (collider, victim, type) triples; empty if none."""
        if self._getCollidingVehiclesNumber() == 0:
            return []
        return [(c.collider, c.victim, c.type) for c in self.api.simulation.getCollisions()]

    def teleports(self) -> int:
        """Vehicles that started teleporting in the last step."""
        return int(self._getStartingTeleportNumber())
