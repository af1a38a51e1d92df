"""The shields in the real SUMO episodes: a policy that always floors it collides on the loops
without one and never with one, nominal or on the track's twin; the shield reads the true state,
not the agent's (faulty) observation; every step's ``cost`` adds up to the episode's conflict
seconds plus the collision price. ``shield="none"`` is the default (the golden trajectories
check that its episodes are the ones they were)."""

import numpy as np
import pytest

from udssc_bench.perturbations.presets import FIXED
from udssc_bench.rewards import COLLISION_COST
from udssc_bench.scoring.protocol import TRACKS, TWINS

FLOOR = np.full(1, 3.0, dtype=np.float32)


def floored(env, seed: int = 0, options=None) -> tuple[float, int, float, list[float]]:
    """One episode with a₊ = +3 for every agent: (return, collision steps, summed cost, speeds)."""
    env.reset(seed=seed, options=options)
    ret, collisions, cost, speeds = 0.0, 0, 0.0, []
    while env.agents:
        _, rew, _, _, infos = env.step(dict.fromkeys(env.agents, FLOOR))
        ret += next(iter(rew.values()))
        collisions += any(i["collided"] for i in infos.values())
        cost += sum(i["cost"] for i in infos.values())
        speeds.append(next(iter(infos.values()))["speed"])
    return ret, collisions, cost, speeds


SCENES = [("circle-v0", "circle-v0", 1200), ("cross-v0", "cross-v0", 1200),
          ("udssc-v2", "udssc-v2", 600)]  # fmt: skip


@pytest.mark.parametrize("shield", ["gipps", "ttc", "defensive"])
@pytest.mark.parametrize(("env_id", "track", "horizon"), SCENES)
def test_flooring_it_never_collides_under_a_shield_nominal_or_on_the_twin(
    make_env, env_id, track, horizon, shield
):
    for levels in ({}, TWINS[track]):
        env = make_env(env_id, alpha=1.0, observation="state", shield=shield,
                       horizon_steps=horizon, **levels)  # fmt: skip
        _, collisions, _, _ = floored(env)
        assert collisions == 0, (levels, env.last_collisions)
        assert env.sim_steps == horizon
        env.close()


@pytest.mark.parametrize("shield", ["gipps", "ttc", "defensive"])
@pytest.mark.parametrize("track", ["udssc-roundabout-state-v0", "merge-state-v0",
                                   "cross-7agents-state-v0"])  # fmt: skip
def test_flooring_it_never_collides_under_a_shield_on_the_scene_tracks(make_env, track, shield):
    """protocol-v6's scene tracks, each with its own config, one whole episode nominal and one
    on its twin (open traffic: the episode ends when its agents have left)."""
    spec = TRACKS[track]
    for levels in ({}, TWINS[track]):
        cfg = {**spec.config, "alpha": 1.0, "shield": shield, **levels}
        env = make_env(spec.env_id, **cfg)
        _, collisions, _, speeds = floored(env)
        assert collisions == 0, (levels, env.last_collisions)
        assert len(speeds) > 100 and max(speeds) > 5.0  # the agents did drive


@pytest.mark.parametrize("env_id", ["circle-v0", "cross-v0"])
def test_without_a_shield_flooring_it_collides_on_the_loops(make_env, env_id):
    env = make_env(env_id, alpha=1.0, observation="state", horizon_steps=1200)
    _, collisions, cost, _ = floored(env)
    assert collisions == 1  # the episode ends on it
    m = env.episode_metrics()
    assert cost == pytest.approx(m["conflict_agent_s"] + COLLISION_COST)


def test_the_cost_adds_up_to_the_conflict_seconds_and_is_lower_under_the_ttc_barrier(make_env):
    costs = {}
    for shield in ("gipps", "ttc"):
        env = make_env("udssc-v2", alpha=1.0, observation="state", shield=shield,
                       horizon_steps=1500)  # fmt: skip
        _, collisions, cost, _ = floored(env)
        m = env.episode_metrics()
        assert collisions == 0
        assert cost == pytest.approx(m["conflict_agent_s"])
        assert m["agent_s"] == pytest.approx(4 * 150.0)  # 4 agents, 150 s
        assert (m["shield_interventions"] > 0) == (shield == "ttc")  # the safe speed is slack
        costs[shield] = cost
        env.close()
    assert costs["ttc"] < costs["gipps"]


def test_the_shield_reads_the_true_state_not_the_faulty_observation(make_env):
    """Sensor faults change what the agent sees and nothing the shield reads: with a constant
    action the shielded episode is the same bit for bit."""
    runs = []
    for levels in ({}, FIXED["sensor"]):
        env = make_env("circle-v0", alpha=1.0, shield="ttc", horizon_steps=600, **levels)
        runs.append(floored(env))
        env.close()
    assert runs[0] == runs[1]


def test_an_alpha_zero_episode_is_the_unshielded_host_on_the_twin_too(make_env):
    """At α = 0 there is no correction to bound: behind a shield the episode is IDM's own, bit
    for bit, so a shielded policy is paired against the host alone. With a host that follows
    at 0.5 s under the twin's lag, ``ttc`` would otherwise bind on more than a thousand steps
    (measured when this rule was added) and change the episode."""
    runs = []
    for shield in ("none", "ttc"):
        env = make_env("circle-v0", alpha=1.0, observation="state", shield=shield,
                       horizon_steps=1200, idm_T_s=0.5, **TWINS["circle-v0"])  # fmt: skip
        runs.append(floored(env, options={"alpha": 0.0}))
        assert env.episode_metrics()["shield_interventions"] == 0
    assert runs[0][0] == runs[1][0] and runs[0][3] == runs[1][3]


def stop_and_go(env, seed: int, period: int = 8) -> int | None:
    """One episode in which every agent brakes fully for ``period`` actions (1 s each), then
    floors it for as many, and so on: the env step of its collision, None if none."""
    env.reset(seed=seed)
    t = 0
    while env.agents:
        a = np.full(1, 3.0 if (t // period) % 2 else -5.0, dtype=np.float32)
        env.step(dict.fromkeys(env.agents, a))
        t += 1
        if env.last_collisions:
            return t
    return None


def test_a_crawl_then_a_dash_meets_a_yielding_human_behind_ttc_and_never_behind_defensive(
    make_env,
):
    """Flow's figure eight, 7 agents and 7 humans. An agent with the right of way that crawls to
    the junction and then speeds up meets a human who judged the gap by the crawl: behind
    ``ttc`` (which keeps the host's right of way) the stop-and-go policy collides in the
    junction, behind ``defensive`` (which also stops for a foe under way that would arrive
    first) it does not, on the same seeds (measured when it was added: ttc collided on seeds
    0, 1 and 2 at 115, 75 and 27 s, defensive on none, nominal or twin)."""
    cfg = dict(n_humans=7, n_agents=7, alpha=1.0, observation="state", horizon_steps=1200)
    env = make_env("cross-v0", shield="ttc", **cfg)
    hit = stop_and_go(env, seed=1)
    assert hit is not None
    assert all(c["type"] == "junction" for c in env.last_collisions)
    env = make_env("cross-v0", shield="defensive", **cfg)
    for seed in (0, 1, 2):
        assert stop_and_go(env, seed) is None, (seed, env.last_collisions)
        assert env.sim_steps == 1200


def test_on_the_bottleneck_flooring_it_collides_behind_ttc_and_never_behind_defensive(make_env):
    """Flow's bottleneck, whose lane drops are zipper merges: flooring it behind ``ttc`` meets a
    merging human in the junction (measured when this was added: seeds 0 and 1 at steps 195 and
    237). ``defensive`` follows the vehicle nearer the merge through it and measures a gap under
    s0 across a lane's end along the route (SUMO's leader search says s0 there); behind it
    flooring it and stop-and-go (20 steps of braking, 20 of flooring: two agents met in the
    merge before the pair was followed through it) never collide."""
    env = make_env("bottleneck-v0", alpha=1.0, observation="state", shield="ttc")
    _, collisions, _, _ = floored(env)
    assert collisions == 1
    assert all(c["type"] == "junction" for c in env.last_collisions)
    # 420 actions (4200 SUMO steps): past every collision the amendments removed (the last at 394)
    env = make_env("bottleneck-v0", alpha=1.0, observation="state", shield="defensive",
                   horizon_steps=4200)  # fmt: skip
    _, collisions, _, speeds = floored(env)
    assert collisions == 0, env.last_collisions
    assert len(speeds) == 420
    assert stop_and_go(env, seed=0, period=20) is None, env.last_collisions
