"""Pictures: time–space diagrams of the loop scenes, speed maps of the city, and the learning
curve every trainer draws.

The field's canonical picture of stop-and-go waves is the time–space diagram: each vehicle's
position along the road against time, coloured by its speed; a wave is a dark band that moves
backwards. On Circle the position runs along the ring; on Cross along the figure eight, with the
junction passes marked; the city has no single road, so its picture is a speed map: every edge
coloured by the mean speed of the vehicles on it, over six windows of the episode. Samples are
taken once per env step (1 s by default). matplotlib (the ``train`` extra).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.rollout import Policy, live_observations

WINDOWS = 6


@dataclass
class Trace:
    """What one episode looked like, sampled once per env step."""

    env_id: str
    label: str
    seed: int
    episode_return: float = 0.0
    t_s: list[float] = field(default_factory=list)
    speed: list[np.ndarray] = field(default_factory=list)
    """per sample: every vehicle's speed [m/s], (N,)"""
    arc_m: list[np.ndarray] = field(default_factory=list)
    """loop scenes: per sample, every vehicle's position along the loop [m], (N,)"""
    augmented: np.ndarray | None = None
    """(N,) bool: which vehicles are agents (loop scenes)"""
    loop_length_m: float = 0.0
    junctions_m: list[float] = field(default_factory=list)
    edge_speed: list[dict[str, tuple[float, int]]] = field(default_factory=list)
    """the city: per window, edge → (sum of speeds [m/s], samples)"""
    net_file: Path | None = None
    road: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=list)
    """open scenes on one road (the merge): per sample, the position along it [m], the speed
    [m/s] and whether each vehicle on it is an agent, for vehicles on that road only"""
    road_t_s: list[float] = field(default_factory=list)
    """the times of the ``road`` samples [s] (at most one a second)"""
    road_marks_m: list[float] = field(default_factory=list)
    """positions along that road to mark (the merge point) [m]"""
    road_mark_label: str = "merge"
    """what the marks are (the legend's name for them)"""
    road_axis_label: str = "position along the highway [m]"
    """what the position along that road is measured along (the y axis's label)"""
    collision: tuple[float, float] | None = None
    """loop scenes: (time [s], position along the loop [m]) of the collision that ended the
    episode, if one did"""


def record_trace(env, policy: Policy, seed: int, label: str, alpha: float | None = None) -> Trace:
    """Play one episode of ``env`` and keep what the pictures need (see :class:`Trace`)."""
    obs, _ = env.reset(seed=seed, options=None if alpha is None else {"alpha": alpha})
    loop = hasattr(env, "arc_positions")
    road = hasattr(env, "highway_position_m")
    cfg = env.config
    tr = Trace(env.metadata["name"], label, seed, net_file=env.net_file())
    if road:
        tr.road_marks_m = list(env.road_marks_m)
        tr.road_mark_label = getattr(env, "road_mark_label", tr.road_mark_label)
        tr.road_axis_label = getattr(env, "road_axis_label", tr.road_axis_label)
    if loop:
        tr.loop_length_m, tr.junctions_m = env.loop_length_m, env.junction_arcs()
        tr.augmented = np.array([v in env.possible_agents for v in env.vehicle_ids])
    else:
        tr.edge_speed = [{} for _ in range(WINDOWS)]
    total = 0.0
    while env.agents:
        obs, rewards, *_ = env.step(policy(live_observations(env, obs)))
        total += next(iter(rewards.values()))
        t = env.sim_steps * cfg.step_length_s
        tr.t_s.append(t)
        tr.speed.append(env.speeds.copy())
        if loop:
            tr.arc_m.append(env.arc_positions())
        elif road:
            if tr.road_t_s and t - tr.road_t_s[-1] < 1.0 - 1e-9:
                continue
            tr.road_t_s.append(t)  # once a second, whatever the decision interval
            x = env.highway_position_m()
            on = ~np.isnan(x)
            agent = np.array([v in env.possible_agents for v in env.vehicle_ids])
            tr.road.append((x[on], env.speeds[on].copy(), agent[on]))
        else:
            w = min(int(WINDOWS * env.sim_steps / cfg.horizon_steps), WINDOWS - 1)
            acc = tr.edge_speed[w]
            for edge, v in zip(env.sim.road_ids(env.vehicle_ids), env.speeds.tolist(), strict=True):
                if not edge.startswith(":"):
                    s, n = acc.get(edge, (0.0, 0))
                    acc[edge] = (s + v, n + 1)
    tr.episode_return = total
    if env.last_collisions:
        t = env.sim_steps * cfg.step_length_s
        tr.label += f", collision at {t:.1f} s"
        if loop:
            k = list(env.vehicle_ids).index(env.last_collisions[0]["collider"])
            tr.collision = (t, float(env.arc_positions()[k]))
    return tr


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(plt, fig, out: Path) -> Path:
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(
        out, metadata={"Software": None}
    )  # no version stamp: the same picture, the same bytes
    plt.close(fig)
    return out


def _finish_timespace(plt, fig, axes, norm, traces: list[Trace], ylabel: str, out: Path) -> Path:
    """A time–space figure's y label, speed colour bar and title, saved to ``out``."""
    axes[0][0].set_ylabel(ylabel)
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=norm)
    fig.colorbar(sm, ax=axes[0].tolist(), label="speed [m/s]", pad=0.01)
    fig.suptitle(f"{traces[0].env_id}, seed {traces[0].seed}: time–space diagram", fontsize=11)
    return _save(plt, fig, out)


def plot_timespace(traces: list[Trace], out: Path) -> Path:
    """Time–space diagrams of loop-scene episodes side by side, one colour scale (speed): each
    vehicle's trajectory as line segments coloured by its speed, the agents' outlined in red."""
    from matplotlib.collections import LineCollection

    plt = _plt()
    vmax = max(float(np.max(np.stack(t.speed))) for t in traces)
    fig, axes = plt.subplots(
        1, len(traces), figsize=(5.5 * len(traces) + 1, 4.6), dpi=120, sharey=True, squeeze=False
    )
    norm = plt.Normalize(0.0, vmax)
    t_end = max(tr.t_s[-1] for tr in traces)  # one time axis: an episode that ended early shows
    for ax, tr in zip(axes[0], traces, strict=True):
        t = np.asarray(tr.t_s)
        arcs, speeds = np.stack(tr.arc_m), np.stack(tr.speed)  # (T, N)
        for k in range(arcs.shape[1]):
            pts = np.stack([t, arcs[:, k]], axis=1)
            seg = np.stack([pts[:-1], pts[1:]], axis=1)
            keep = np.diff(arcs[:, k]) >= 0  # no segment across the lap seam
            if tr.augmented[k]:
                ax.add_collection(LineCollection(seg[keep], colors="red", linewidths=2.6))
            lc = LineCollection(seg[keep], cmap="viridis", norm=norm, linewidths=0.9)
            lc.set_array(0.5 * (speeds[:-1, k] + speeds[1:, k])[keep])
            ax.add_collection(lc)
        for j, arc in enumerate(tr.junctions_m):
            ax.axhline(
                arc, color="black", lw=0.8, ls="--", label="junction pass" if j == 0 else None
            )
        ax.plot([], [], color="red", lw=2.6, label="augmented vehicle")
        if tr.collision is not None:
            ax.plot(*tr.collision, marker="X", ms=13, color="black", mec="white", ls="none",
                    label="collision (episode ends)")  # fmt: skip
        ax.set_title(f"{tr.label}: return {tr.episode_return:.1f}", fontsize=10)
        ax.set_xlabel("time [s]")
        ax.set_xlim(0, t_end)
        ax.set_ylim(0, tr.loop_length_m)
        ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    return _finish_timespace(plt, fig, axes, norm, traces, "position along the road [m]", out)


def plot_speed_map(traces: list[Trace], out: Path) -> Path:
    """The city: every edge coloured by its mean speed, one row of windows per trace."""
    from matplotlib.collections import LineCollection

    from udssc_bench.sim.net_file import read_net

    plt = _plt()
    net = read_net(traces[0].net_file, internal=False)
    shapes = {e.getID(): np.asarray(e.getShape())[:, :2] for e in net.getEdges()}
    vmax = max((s / n for tr in traces for w in tr.edge_speed for s, n in w.values()), default=1)
    rows = len(traces)
    fig, axes = plt.subplots(
        rows,
        WINDOWS,
        figsize=(3.1 * WINDOWS + 1.2, 3.2 * rows + 0.5),
        dpi=110,
        squeeze=False,
        layout="constrained",
    )
    cmap = plt.get_cmap("viridis")
    span = traces[0].t_s[-1] / WINDOWS
    for r, tr in enumerate(traces):
        for w, ax in enumerate(axes[r]):
            acc = tr.edge_speed[w]
            lines = [shapes[e] for e in shapes]
            colors = [
                cmap(acc[e][0] / acc[e][1] / vmax) if e in acc else (0.8, 0.8, 0.8, 1.0)
                for e in shapes
            ]
            ax.add_collection(LineCollection(lines, colors=colors, linewidths=1.6))
            ax.autoscale()
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{w * span:.0f}–{(w + 1) * span:.0f} s", fontsize=8)
        axes[r][0].set_ylabel(f"{tr.label}\nreturn {tr.episode_return:.0f}", fontsize=9)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, vmax))
    fig.colorbar(sm, ax=axes.ravel().tolist(), label="mean speed on the edge [m/s] (gray: empty)")
    fig.suptitle(f"{traces[0].env_id}, seed {traces[0].seed}: speed map", fontsize=11)
    return _save(plt, fig, out)


def plot_road_timespace(traces: list[Trace], out: Path) -> Path:
    """Time–space diagrams of an open scene's one road (the merge's highway, the bottleneck's
    road, the roundabout's west route) side by side: every vehicle on it once a second as a
    point coloured by its speed, the agents' ringed in red. A blank stretch is an env step that
    ran on while no agent was on the road."""
    plt = _plt()
    vmax = max(float(max((s.max() for _, s, _ in t.road if s.size), default=1.0)) for t in traces)
    fig, axes = plt.subplots(
        1, len(traces), figsize=(5.5 * len(traces) + 1, 4.6), dpi=120, sharey=True, squeeze=False
    )
    norm = plt.Normalize(0.0, vmax)
    for ax, tr in zip(axes[0], traces, strict=True):
        t = np.concatenate(
            [np.full(x.size, ti) for ti, (x, _, _) in zip(tr.road_t_s, tr.road, strict=True)]
        )
        x = np.concatenate([x for x, _, _ in tr.road])
        v = np.concatenate([s for _, s, _ in tr.road])
        a = np.concatenate([g for _, _, g in tr.road])
        ax.scatter(t[a], x[a], s=9, facecolors="none", edgecolors="red", linewidths=0.8,
                   label="augmented vehicle")  # fmt: skip
        ax.scatter(t, x, c=v, cmap="viridis", norm=norm, s=1.5, linewidths=0)
        for j, m in enumerate(tr.road_marks_m):
            mark = tr.road_mark_label if j == 0 else None
            ax.axhline(m, color="black", lw=0.8, ls="--", label=mark)
        ax.set_title(f"{tr.label}: return {tr.episode_return:.1f}", fontsize=10)
        ax.set_xlabel("time [s]")
        ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    return _finish_timespace(plt, fig, axes, norm, traces, traces[0].road_axis_label, out)


def plot_episode(traces: list[Trace], out: Path) -> Path:
    """The scene's picture: a time–space diagram on a loop or on an open scene's one road, a
    speed map in the city."""
    if traces[0].arc_m:
        return plot_timespace(traces, out)
    if traces[0].road:
        return plot_road_timespace(traces, out)
    return plot_speed_map(traces, out)


def plot_learning_curve(
    metrics: list[dict],
    path: Path,
    title: str,
    mean_label: str = "population mean",
    levels: tuple[tuple[float, str], ...] = (),
) -> None:
    """Population mean (band: min–max), IDM on the same seeds, and θ's own episodes; series that
    a trainer does not record (NaN or absent) are left out. ``levels``: horizontal lines
    (return, label), e.g. a final evaluation."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not metrics:
        return

    def series(key: str) -> list[float] | None:
        ys = [float(m.get(key, np.nan)) for m in metrics]
        return ys if np.isfinite(ys).any() else None

    it = [m["iteration"] for m in metrics]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    lo, hi = series("min_return"), series("max_return")
    if lo and hi:
        ax.fill_between(it, lo, hi, alpha=0.2, label="population min–max")
    ax.plot(it, [m["mean_return"] for m in metrics], label=mean_label)
    if idm := series("idm_return"):
        ax.plot(it, idm, "k--", lw=1, label="IDM (α = 0), same seed")
    pts = [(m["iteration"], r) for m in metrics for r in m.get("theta_returns", [])]
    if pts:
        ax.plot(*zip(*pts, strict=True), "o", ms=4, label="θ episodes")
    for (y, label), style in zip(levels, ("k:", "r-.", "g--"), strict=False):
        ax.axhline(y, color=style[0], ls=style[1:], lw=1.2, label=label)
    ax.set_xlabel("iteration")
    ax.set_ylabel("episode return")
    ax.set_title(title)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
