"""``udssc-bench bench``: the speed figures of the design targets, measured side by side.

Per scene, in one process (one core), on one SUMO backend (libsumo, or TraCI with
``--sumo-backend traci``, both sides of the ratio alike): bare SUMO steps on the same network and
vehicles (SUMO's own car following, no Python in the loop; on an open scene, whose arrivals the env
inserts, the time inside SUMO's own steps of the env's episode), full env steps with a random policy
(IDM for every driver, speed commands, reward, rasters), and the ego raster alone. Figures are
reported as rates and as ratios against bare SUMO measured in the same run, in pairs right after
each other: absolute times drift on shared machines.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from udssc_bench.envs.base import HUMAN_TYPE
from udssc_bench.evaluation.rollout import live_observations, random_policy
from udssc_bench.raster import footprints
from udssc_bench.registry import make, resolve


def _best_of(repeats: int, fn) -> float:
    return min(fn() for _ in range(repeats))


def bare_step_s(env, steps: int = 3000) -> float:
    """Seconds per bare SUMO step on the scene's network and vehicles (closed scenes; the
    training bench uses it too)."""
    env.reset(seed=0)
    # Where SUMO's IDM drives the humans (the city), the agents' placeholder type (Krauss) would
    # drive differently once released: bare SUMO is every vehicle on the humans' IDM.
    env.sim.release(env.vehicle_ids, HUMAN_TYPE if env.native_humans else None)
    t = time.perf_counter()
    for _ in range(steps):
        env.sim.step()
    return (time.perf_counter() - t) / steps


def _time_sumo_steps(env) -> dict[str, float]:
    """Open scenes, whose traffic the env itself inserts step by step: time SUMO's own steps
    inside the coming episode (its seconds ``s`` over ``n`` steps), the same inflows and
    vehicles as the env's, since bare SUMO alone would not replay the arrivals."""
    sim, step, acc = env.sim, env.sim.step, {"s": 0.0, "n": 0}

    def timed() -> None:
        t = time.perf_counter()
        step()
        acc["s"] += time.perf_counter() - t
        acc["n"] += 1

    sim.step = timed  # on the instance; ``del env.sim.step`` restores the class's
    return acc


def bench_scene(env_id: str, repeats: int = 3, bare_steps: int = 3000, **config: Any) -> dict:
    """Speed figures of one scene (see the module docstring). Times are per core, in seconds.

    Bare SUMO and an env episode are measured in pairs, one right after the other, ``repeats``
    times: the ratio is the median of the pairs' ratios (both sides of a pair see the same load
    on a shared machine), the rates are the best of each side.
    """
    env = make(env_id, **config)
    try:
        pairs = []
        for rep in range(repeats):
            bare = None if env.open_traffic() else bare_step_s(env, bare_steps)
            obs, _ = env.reset(seed=100 + rep)
            policy = random_policy(env, seed=rep)
            inside = _time_sumo_steps(env) if bare is None else None
            t = time.perf_counter()
            while env.agents:
                # open scenes: a step also returns the last observation of an agent that left
                obs, *_ = env.step(policy(live_observations(env, obs)))
            elapsed = time.perf_counter() - t
            if inside is not None:  # the same episode's own SUMO steps, warm-up excluded
                del env.sim.step
                bare = inside["s"] / max(inside["n"], 1)
            pairs.append((bare, elapsed, env.sim_steps))
        bare_s = min(p[0] for p in pairs)
        ep_s, ep_steps = min((p[1], p[2]) for p in pairs)
        env_s = ep_s / ep_steps
        by_repeat = [(p[1] / p[2]) / p[0] for p in pairs]

        ids = env.vehicle_ids  # this episode's vehicles (agents are drawn per seed)
        pos, heading = env.sim.poses(ids)
        centres, corners = footprints(
            pos, heading, env.config.vehicle_length_m, env.config.vehicle_width_m
        )
        ras = env.rasterizer
        out = np.empty((ras.size, ras.size), np.uint8)
        agents = env.view.agent_rows  # the bench measures the env's own raster path
        if not len(agents):  # an open scene whose agents all left: any vehicle as the ego
            agents = np.zeros(1, dtype=np.int64)
        n_frames = 2000

        def raster() -> float:
            t = time.perf_counter()
            for k in range(n_frames):
                ras.render_into(out, int(agents[k % len(agents)]), centres, corners, heading)
            return (time.perf_counter() - t) / n_frames

        raster_s = _best_of(repeats, raster)

        def frames() -> float:  # poses from SUMO + footprints + one raster per agent
            t = time.perf_counter()
            for _ in range(200):
                env.view.draw_frames()
            return (time.perf_counter() - t) / (200 * len(agents))

        frame_s = _best_of(repeats, frames)
    finally:
        env.close()
    return {
        "env": resolve(env_id),
        "backend": env.config.sumo_backend,
        "vehicles": len(ids),
        "agents": len(agents),
        "bare_sumo_steps_per_s": 1.0 / bare_s,
        "env_sim_steps_per_s": 1.0 / env_s,
        "env_over_bare_ratio": float(np.median(by_repeat)),
        "env_over_bare_by_repeat": by_repeat,
        "raster_agent_frames_per_s": 1.0 / raster_s,
        "frame_with_pose_read_per_s": 1.0 / frame_s,
        "episode_s": ep_s,
        "episode_sim_steps": ep_steps,
        "episode_over_bare_ratio": ep_s / (bare_s * ep_steps),
    }


def bench_recording(env_id: str, **config: Any) -> dict:
    """Env steps/s of one episode (IDM) without and with Rerun recording to a temporary file."""
    import tempfile
    from pathlib import Path

    from udssc_bench.evaluation.rollout import run_episode, zero_policy
    from udssc_bench.replay import record_episode

    env = make(env_id, **config)
    try:
        t = time.perf_counter()
        plain = run_episode(env, zero_policy, seed=0)
        plain_s = time.perf_counter() - t
        with tempfile.TemporaryDirectory() as tmp:
            t = time.perf_counter()
            record_episode(env, zero_policy, 0, Path(tmp) / "bench.rrd")
            rec_s = time.perf_counter() - t
            size = (Path(tmp) / "bench.rrd").stat().st_size
    finally:
        env.close()
    return {
        "env": resolve(env_id),
        "env_steps_per_s": plain.env_steps / plain_s,
        "env_steps_per_s_recording": plain.env_steps / rec_s,
        "recording_slowdown": rec_s / plain_s,
        "rrd_bytes_per_env_step": size / plain.env_steps,
    }


def bench_cli(repeats: int = 5) -> dict[str, Any]:
    """Wall time of ``udssc-bench --help`` in a fresh interpreter (target ≤ 0.5 s) and of a
    bare ``python -c pass`` beside it, best of ``repeats``."""
    import subprocess
    import sys

    def best(args: list[str]) -> float:
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            subprocess.run([sys.executable, *args], check=True, capture_output=True)
            times.append(time.perf_counter() - t)
        return min(times)

    help_s = best(["-m", "udssc_bench.cli", "--help"])
    bare_s = best(["-c", "pass"])
    return {"cli_help_s": help_s, "python_startup_s": bare_s, "target_s": 0.5}


def format_table(rows: list[dict]) -> str:
    """A plain-text table of bench rows with the targets."""
    cols = [
        ("env", "env", "{}"),
        ("backend", "backend", "{}"),
        ("vehicles", "veh", "{}"),
        ("agents", "agents", "{}"),
        ("bare_sumo_steps_per_s", "bare SUMO steps/s", "{:,.0f}"),
        ("env_sim_steps_per_s", "env sim-steps/s", "{:,.0f}"),
        ("env_over_bare_ratio", "env/bare (≤2; ≤3 at 32 agents)", "{:.2f}×"),
        ("raster_agent_frames_per_s", "raster frames/s (≥60k)", "{:,.0f}"),
        ("frame_with_pose_read_per_s", "frames/s incl. poses (≥20k)", "{:,.0f}"),
        ("episode_s", "episode s (≤0.5 Circle)", "{:.3f}"),
    ]
    return text_table(rows, cols)


def text_table(rows: list[dict], cols: list[tuple[str, str, str]]) -> str:
    """Rows as a right-aligned plain-text table; ``cols``: (key, header, format) each."""
    table = [[h for _, h, _ in cols]]
    table += [[fmt.format(r[k]) for k, _, fmt in cols] for r in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(cols))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(row, widths, strict=True)) for row in table]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
