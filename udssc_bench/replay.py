"""Rerun recordings of episodes: the whole scene, every vehicle, and what each agent saw.

Entity paths (constants below): the road map once (static, lane centre lines), every vehicle's
oriented footprint as a closed line strip with its label and a trail of recent positions, each
agent's raster frames as grayscale images, and time series. Map y is flipped (y ↦ −y) because
Rerun's 2D views point y down. Timelines: ``step`` (SUMO steps since the episode began) and
``sim_time`` (seconds). One row per env step (``action_interval_s``; use 0.1 s for every SUMO step).
Pinned to rerun-sdk 0.41 (its logging and reading APIs change between releases).
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.envs.base import TrafficEnv
from udssc_bench.evaluation.rollout import Policy, live_observations

MAP = "world/map"
VEHICLES = "world/vehicles"
TRAILS = "world/trails"
AGENTS = "agents"
PLOTS = "plots"
EVENTS = "events/collisions"
AGENT_EVENTS = "events/agents"
STEP = "step"
SIM_TIME = "sim_time"

HUMAN_RGB = (150, 150, 150)
AUGMENTED_RGB = (230, 60, 50)
TRAIL_STEPS = 30


def vehicle_path(vid: str) -> str:
    return f"{VEHICLES}/{vid}"


def raster_path(agent: str, frame: int) -> str:
    return f"{AGENTS}/{agent}/raster/{frame}"


def state_path(agent: str) -> str:
    return f"{AGENTS}/{agent}/state"


def agent_plot_path(agent: str, quantity: str) -> str:
    return f"{PLOTS}/agents/{agent}/{quantity}"


def flip(xy: np.ndarray) -> np.ndarray:
    """World (x, y) → Rerun 2D view (x, −y)."""
    out = np.array(xy, dtype=np.float32, copy=True)
    out[..., 1] *= -1.0
    return out


def blueprint(agents: list[str], images: bool = True):
    """Map view on the left; the agents' observations side by side (images, or bar charts of
    vector observations) and the plots on the right."""
    import rerun.blueprint as rrb

    if images:
        rasters = [rrb.Spatial2DView(origin=f"{AGENTS}/{a}/raster", name=a) for a in agents]
    else:
        rasters = [rrb.BarChartView(origin=state_path(a), name=a) for a in agents]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial2DView(origin="world", name="scene"),
            rrb.Vertical(
                rrb.Grid(*rasters, name="agent rasters") if rasters else rrb.Vertical(),
                rrb.TimeSeriesView(origin=PLOTS, name="plots"),
                row_shares=[1, 1],
            ),
            column_shares=[3, 2],
        ),
        collapse_panels=True,
    )


FLUSH_ROWS = 50
"""env steps of footprints and trails buffered before they are sent (a spawned viewer: 5)"""


class _StripColumn:
    """One entity's buffered rows: a line strip and its colour per row; one label and radius."""

    def __init__(self, label: str | None, radius: float) -> None:
        self.label, self.radius = label, radius
        self.clear()

    def add(self, step: int, strip: np.ndarray, color) -> None:
        self.steps.append(step)
        self.strips.append(strip)
        self.colors.append(color)

    def clear(self) -> None:
        self.steps: list[int] = []
        self.strips: list[np.ndarray] = []
        self.colors: list = []


class EpisodeRecorder:
    """Writes one episode of ``env`` to a .rrd file (or a spawned viewer)."""

    def __init__(self, env: TrafficEnv, out: Path | None, spawn: bool = False) -> None:
        import rerun as rr

        self.rr, self.env = rr, env
        self.rec = rr.RecordingStream("udssc_bench", recording_id=None)
        images = len(env.observation_space(env.possible_agents[0]).shape) == 3
        bp = blueprint(list(env.possible_agents), images)
        if out is not None:
            Path(out).parent.mkdir(parents=True, exist_ok=True)
            self.rec.save(str(out), default_blueprint=bp)
        if spawn:
            self.rec.spawn(default_blueprint=bp)
        self.trails: dict[str, deque] = {}
        self.shown: set[str] = set()
        # footprints and trails wait here and go out as columns: one send_columns call per
        # entity and flush instead of one log call per vehicle and step (most of a recording's
        # cost); a spawned viewer gets them sooner
        self._columns: dict[str, _StripColumn] = {}
        self._flush_every = 5 if spawn else FLUSH_ROWS
        self._logged = 0

    # One function per stream ------------------------------------------------------------------
    def log_map(self) -> None:
        """The network's lane centre lines, once, as static geometry."""
        from udssc_bench.sim.net_file import read_net

        net = read_net(self.env.net_file())
        strips = [
            flip(np.asarray(ln.getShape())[:, :2])
            for e in net.getEdges(withInternal=True)
            for ln in e.getLanes()
        ]
        self.rec.log(
            MAP, self.rr.LineStrips2D(strips, colors=[(70, 70, 70)], radii=0.8), static=True
        )

    def log_vehicles(self) -> None:
        """Footprints, labels and trails of every vehicle; vehicles that left are cleared."""
        rr, env = self.rr, self.env
        ids, kinds, centres, corners, _ = env.vehicle_states()
        step = env.sim_steps
        boxes = flip(np.concatenate([corners, corners[:, :1]], axis=1))  # closed, (N, 5, 2)
        heads = flip(centres)
        for vid, aug, head, box in zip(ids, kinds, heads, boxes, strict=True):
            color = AUGMENTED_RGB if aug else HUMAN_RGB
            self._column(vehicle_path(vid), vid, 0.25).add(step, box, color)
            trail = self.trails.setdefault(vid, deque(maxlen=TRAIL_STEPS))
            trail.append(head)
            if len(trail) > 1:
                self._column(f"{TRAILS}/{vid}", None, 0.15).add(step, np.array(trail), color)
        for gone in self.shown - set(ids):
            self.rec.log(vehicle_path(gone), rr.Clear(recursive=True))
            self.rec.log(f"{TRAILS}/{gone}", rr.Clear(recursive=True))
        self.shown = set(ids)
        self._logged += 1
        if self._logged % self._flush_every == 0:
            self.flush_vehicles()

    def _column(self, path: str, label: str | None, radius: float) -> _StripColumn:
        col = self._columns.get(path)
        if col is None:
            col = self._columns[path] = _StripColumn(label, radius)
        return col

    def flush_vehicles(self) -> None:
        """Send the buffered footprints and trails (each entity's rows in one call)."""
        for path, col in self._columns.items():
            if col.steps:
                self._send(path, col)
                col.clear()

    def _send(self, path: str, col: _StripColumn) -> None:
        rr, n = self.rr, len(col.steps)
        extra = {"labels": [col.label] * n} if col.label is not None else {}
        self.rec.send_columns(
            path,
            indexes=[
                rr.TimeColumn(STEP, sequence=col.steps),
                rr.TimeColumn(SIM_TIME, duration=[self._seconds(k) for k in col.steps]),
            ],
            columns=rr.LineStrips2D.columns(
                strips=col.strips, colors=col.colors, radii=[col.radius] * n, **extra
            ),
        )

    def log_rasters(self, obs: dict[str, np.ndarray]) -> None:
        """Each agent's observation: one grayscale image per frame or channel (oldest first;
        float channels in [0, 1] scaled to 0–255), or a bar chart of a vector observation."""
        for agent, o in obs.items():
            if o.ndim == 1:
                self.rec.log(state_path(agent), self.rr.BarChart(o.astype(np.float32)))
                continue
            for k in range(o.shape[-1]):
                img = o[..., k] if o.dtype == np.uint8 else np.clip(o[..., k] * 255, 0, 255)
                self.rec.log(
                    raster_path(agent, k), self.rr.Image(np.ascontiguousarray(img.astype(np.uint8)))
                )

    def log_series(self, rewards: dict[str, float], infos: dict[str, dict]) -> None:
        """Per-agent speed, a₀, a₊, a; the step reward, v_avg, v_std; collisions as events."""
        rr = self.rr
        for agent, info in infos.items():
            for q in ("speed", "a0", "a_plus", "a"):
                self.rec.log(agent_plot_path(agent, q), rr.Scalars([info[q]]))
        if infos:
            first = next(iter(infos.values()))
            self.rec.log(f"{PLOTS}/v_avg", rr.Scalars([first["v_avg"]]))
            self.rec.log(f"{PLOTS}/v_std", rr.Scalars([first["v_std"]]))
            for c in self.env.last_collisions if first["n_collisions"] else ():
                self.rec.log(
                    EVENTS,
                    rr.TextLog(
                        f"collision: {c['collider']} → {c['victim']} ({c['type']})", level="ERROR"
                    ),
                )
        if rewards:
            self.rec.log(f"{PLOTS}/reward", rr.Scalars([float(next(iter(rewards.values())))]))

    def log_comings_and_goings(self, entered: set[str], infos: dict[str, dict]) -> None:
        """Open traffic: an event per agent that entered or left; a leaver's rasters are cleared."""
        rr = self.rr
        for agent in sorted(entered):
            self.rec.log(AGENT_EVENTS, rr.TextLog(f"{agent} entered the city", level="INFO"))
        for agent, info in infos.items():
            if info.get("left_city"):
                self.rec.log(AGENT_EVENTS, rr.TextLog(f"{agent} left the city", level="INFO"))
                shape = self.env.observation_space(agent).shape
                if len(shape) == 1:
                    self.rec.log(state_path(agent), rr.Clear(recursive=False))
                for k in range(shape[-1] if len(shape) > 1 else 0):
                    self.rec.log(raster_path(agent, k), rr.Clear(recursive=False))

    def set_time(self) -> None:
        steps = self.env.sim_steps
        self.rec.set_time(STEP, sequence=steps)
        self.rec.set_time(SIM_TIME, duration=self._seconds(steps))

    def _seconds(self, steps: int) -> float:
        """Simulated time [s] of a SUMO step count (the ``sim_time`` timeline)."""
        return steps * self.env.config.step_length_s

    def close(self) -> None:
        self.flush_vehicles()
        self.rec.flush()
        self.rec.disconnect()


def record_episode(
    env: TrafficEnv,
    policy: Policy,
    seed: int,
    out: Path | None,
    alpha: float | None = None,
    spawn: bool = False,
) -> dict[str, Any]:
    """Play one episode with ``policy`` and record it; returns a short summary."""
    rec = EpisodeRecorder(env, out, spawn)
    obs, infos = env.reset(seed=seed, options=None if alpha is None else {"alpha": alpha})
    rec.log_map()
    total, steps = 0.0, 0
    rec.set_time()
    rec.log_vehicles()
    rec.log_rasters(obs)
    while env.agents:
        before = set(env.agents)
        obs, rewards, _, _, infos = env.step(policy(live_observations(env, obs)))
        total += float(next(iter(rewards.values()))) if rewards else 0.0
        steps += 1
        rec.set_time()
        rec.log_vehicles()
        rec.log_rasters(live_observations(env, obs) if env.agents else obs)
        rec.log_series(rewards, infos)
        rec.log_comings_and_goings(set(infos) - before, infos)
    rec.close()
    return {
        "episode_return": total,
        "env_steps": steps,
        "sim_steps": env.sim_steps,
        "out": None if out is None else str(out),
    }
