"""Rerun recordings, read back with Rerun's own .rrd reader."""

import shutil
import subprocess
from collections import defaultdict

import numpy as np
import pytest

pytest.importorskip("rerun")
from rerun.chunk import RrdReader  # noqa: E402

from udssc_bench.evaluation.rollout import zero_policy  # noqa: E402
from udssc_bench.replay import MAP, raster_path, record_episode, vehicle_path  # noqa: E402


def read_back(path, values=lambda entity: True):
    """{entity path: list of (step, record batch row dict)} for every temporal chunk, and the
    static entity paths. Where ``values(entity path)`` is false, a row holds only its step
    (rasters and footprints as Python lists are most of the reading's cost)."""
    rows, static = defaultdict(list), set()
    for chunk in RrdReader(path).stream():
        if chunk.is_static:
            static.add(chunk.entity_path)
            continue
        batch = chunk.to_record_batch()
        full = values(chunk.entity_path)
        keep = [c for c in batch.schema.names if c == "step" or (full and ":" in c)]  # no stamps
        table = batch.select(keep).to_pylist()
        for row in table:
            rows[chunk.entity_path].append(row)
    for v in rows.values():
        v.sort(key=lambda r: r["step"])
    return rows, static


class Tap:
    """A policy that remembers every observation and the vehicles' positions it saw."""

    def __init__(self, env):
        self.env, self.obs, self.poses = env, [], []

    def __call__(self, obs):
        self.obs.append({a: o.copy() for a, o in obs.items()})
        ids, _, centres, _, _ = self.env.vehicle_states()
        self.poses.append((self.env.sim_steps, dict(zip(ids, centres.tolist(), strict=True))))
        return zero_policy(obs)


@pytest.mark.parametrize("env_id", ["circle-v0", "cross-v0"])
def test_recording_reads_back_with_the_env_state(env_id, make_env, tmp_path):
    env = make_env(env_id, horizon_steps=200, warmup_steps=0)
    tap = Tap(env)
    out = tmp_path / "ep.rrd"
    res = record_episode(env, tap, seed=3, out=out)
    rows, static = read_back(out)
    assert "/" + MAP in static
    n_logged = res["env_steps"] + 1  # the reset state plus every step
    veh = rows["/" + vehicle_path("human_1")]
    assert len(veh) == n_logged and [r["step"] for r in veh][:3] == [0, 10, 20]
    # the logged footprint is centred where the env had the vehicle (y flipped for Rerun)
    for step, poses in tap.poses[:5]:
        row = next(r for r in veh if r["step"] == step)
        strip = np.array(row["LineStrips2D:strips"][0])
        centre = strip[:4].mean(axis=0)
        assert np.allclose(centre, [poses["human_1"][0], -poses["human_1"][1]], atol=1e-3)
    # raster images equal the observations the policy received
    for k in range(5):
        imgs = rows["/" + raster_path("av_0", k)]
        assert len(imgs) == n_logged
        for i, obs in enumerate(tap.obs[:4]):
            buf = np.frombuffer(bytes(imgs[i]["Image:buffer"][0]), np.uint8)
            assert np.array_equal(buf.reshape(100, 100), obs["av_0"][..., k])
    assert any(p.startswith("/plots/agents/av_0/") for p in rows)
    rerun = shutil.which("rerun")
    if rerun:
        proc = subprocess.run([rerun, "rrd", "verify", str(out)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr


def test_replay_cli_records_every_agent_of_a_multi_agent_scene(tmp_path, capsys):
    from udssc_bench.cli import main

    out = tmp_path / "city.rrd"
    rc = main(
        [
            "replay",
            "--env",
            "udssc",
            "--n-agents",
            "3",
            "--horizon-steps",
            "50",
            "--warmup-steps",
            "0",
            "--out",
            str(out),
            "--json",
        ]
    )
    assert rc == 0
    rows, _ = read_back(out, values=lambda entity: False)
    for agent in ("av_0", "av_1", "av_2"):
        assert len(rows["/" + raster_path(agent, 4)]) >= 2
    assert sum(p.startswith("/world/vehicles/") for p in rows) == 60


def test_open_traffic_recording_has_comings_and_goings(make_env, tmp_path):
    from udssc_bench.replay import AGENT_EVENTS

    env = make_env("udssc-v1", traffic="open", n_agents=2)
    out = tmp_path / "open.rrd"
    res = record_episode(env, zero_policy, seed=1, out=out)
    rows, _ = read_back(out, values=lambda entity: entity == "/" + AGENT_EVENTS)
    events = [(r["step"], r["TextLog:text"][0]) for r in rows["/" + AGENT_EVENTS]]
    assert [t for _, t in events] == [
        "av_1 entered the city",
        "av_0 left the city",
        "av_1 left the city",
    ]
    # av_1 left last, with no agent to come: its final step ran on to the horizon
    assert res["sim_steps"] == env.config.horizon_steps
    assert events[-1][0] == env.config.horizon_steps
    first_av1 = min(r["step"] for r in rows["/" + raster_path("av_1", 4)])
    assert first_av1 == events[0][0]
    vehicles = [p for p in rows if p.startswith("/world/vehicles/")]
    assert sum("/in_" in p for p in vehicles) > 20  # vehicles that came in at the gates


def test_state_observations_are_recorded_as_bar_charts(make_env, tmp_path):
    from udssc_bench.replay import state_path

    env = make_env("circle-v0", observation="state", horizon_steps=100)
    tap = Tap(env)
    out = tmp_path / "state.rrd"
    record_episode(env, tap, seed=2, out=out)
    rows, _ = read_back(out)
    bars = rows["/" + state_path("av_0")]
    assert len(bars) == len(tap.obs) + 1  # reset + every step
    first = bars[0]["BarChart:values"][0]  # a tensor: shape and buffer
    assert first["shape"] == [21]
    assert np.allclose(first["buffer"], tap.obs[0]["av_0"], atol=1e-6)
    assert not any("raster" in p for p in rows)
