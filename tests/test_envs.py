"""The loop scenes (Circle, Cross) and every registered env on the real SUMO (libsumo): spaces,
PettingZoo's API test, determinism, collisions, actions."""

import pickle

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import udssc_bench
from udssc_bench.config import ConfigError
from udssc_bench.drivers import IDMParams, idm_acceleration
from udssc_bench.envs.actions import ActionError
from udssc_bench.raster import EGO, VEHICLE
from udssc_bench.sim.connection import SumoBusyError

SCENES = list(udssc_bench.ENVS)  # every registered env
OPEN = tuple(e for e in SCENES if udssc_bench.make(e).open_traffic())
"""scenes whose default is open traffic (agents come and go: tests/test_merge.py,
tests/test_roundabout.py)"""
CLOSED = [e for e in SCENES if e not in OPEN]
SHORT = {"horizon_steps": 300, "warmup_steps": 0}


@pytest.mark.parametrize("env_id", SCENES)
def test_parallel_api(env_id, make_env):
    env = make_env(env_id, **SHORT)
    parallel_api_test(env, num_cycles=40)


@pytest.mark.parametrize("env_id", CLOSED)
def test_spaces_and_first_observation(env_id, make_env):
    env = make_env(env_id)
    obs, infos = env.reset(seed=1)
    assert env.agents == env.possible_agents and "av_0" in env.agents
    space = env.observation_space("av_0")
    assert space.shape == (100, 100, 5) and space.dtype == np.uint8
    assert space.contains(obs["av_0"])
    act = env.action_space("av_0")
    assert act.shape == (1,) and act.low[0] == -5.0 and act.high[0] == 3.0
    o = obs["av_0"]
    assert all(np.array_equal(o[..., 0], o[..., k]) for k in range(5))  # filled with frame 1
    assert (o == EGO).any()
    if not env_id.startswith("udssc"):  # the city may have nobody within 25 m at the start
        assert (o == VEHICLE).any()


def test_frames_advance_once_per_simulated_second(make_env):
    env = make_env("circle-v0", action_interval_s=0.1)
    obs, _ = env.reset(seed=0)
    zero = {"av_0": np.zeros(1, np.float32)}
    for _ in range(9):
        obs2, *_ = env.step(zero)
        assert np.array_equal(obs2["av_0"], obs["av_0"])
    obs3, *_ = env.step(zero)
    assert np.array_equal(obs3["av_0"][..., 3], obs["av_0"][..., 4])  # shifted by one
    assert not np.array_equal(obs3["av_0"][..., 4], obs["av_0"][..., 4])


@pytest.mark.parametrize("env_id", CLOSED)
def test_other_vehicles_are_drawn_where_sumo_has_them(env_id, make_env):
    from udssc_bench.raster import footprints

    env = make_env(env_id)
    env.reset(seed=3)
    cfg = env.config
    ras = env.rasterizer
    ego = env.vehicle_ids.index("av_0")
    seen = 0
    for _ in range(60):
        obs, *_ = env.step({a: np.zeros(1) for a in env.agents})
        pos, heading = env.sim.poses(env.vehicle_ids)
        centres, _ = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        img = obs["av_0"][..., -1]
        for i in range(len(centres)):
            d = np.linalg.norm(centres[i] - centres[ego])
            if i == ego or d > cfg.obs_radius_m - 4:
                continue
            u, v = ras.to_pixel(centres[ego], heading[ego], centres[i])
            assert img[int(round(v)), int(round(u))] == VEHICLE, f"vehicle {i} at {d:.1f} m"
            seen += 1
    assert seen >= 10


@pytest.mark.parametrize("env_id", CLOSED)
def test_full_episode_is_deterministic_and_seeds_differ(env_id, make_env):
    env = make_env(env_id, alpha=0.5)

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        frames, rewards = [np.stack(list(obs.values()))], []
        while env.agents:
            acts = {a: rng.uniform(-5, 3, 1).astype(np.float32) for a in env.agents}
            obs, r, *_ = env.step(acts)
            frames.append(np.stack(list(obs.values())))
            rewards.append(r["av_0"])
        return np.stack(frames), np.array(rewards)

    f1, r1 = episode(7)
    f2, r2 = episode(7)
    f3, r3 = episode(8)
    assert len(r1) == 300 or env_id.startswith("udssc")  # a city episode may end in a crash
    assert np.array_equal(f1, f2) and np.array_equal(r1, r2)
    assert not np.array_equal(r1, r3)


def test_alpha_zero_is_plain_idm_and_a0_is_the_formula(make_env):
    env = make_env("circle-v0", alpha=0.0, noise_std=0.0, warmup_steps=50, action_interval_s=0.1)
    env.reset(seed=0)
    ids = env.vehicle_ids
    i = ids.index("av_0")
    v = env.sim.speeds(ids)
    lead, gap = env.sim.leaders(ids, {x: k for k, x in enumerate(ids)}, 200.0, 2.0)
    j = lead[i]
    expected = idm_acceleration(v[[i]], v[[j]], gap[[i]], IDMParams())[0]
    _, _, _, _, infos = env.step({"av_0": np.array([-5.0])})
    assert infos["av_0"]["a_plus"] == -5.0
    assert infos["av_0"]["a0"] == pytest.approx(float(expected), abs=1e-3)
    assert infos["av_0"]["a"] == pytest.approx(infos["av_0"]["a0"])  # α = 0 ignores a₊
    # and the speed SUMO then reports is v + a·dt
    assert env.sim.speeds(ids)[i] == pytest.approx(v[i] + 0.1 * infos["av_0"]["a"], abs=1e-6)


def test_bad_actions_raise_clear_errors_and_big_ones_are_clipped(make_env):
    env = make_env("circle-v0", alpha=1.0)
    env.reset(seed=0)
    with pytest.raises(ActionError, match="finite"):
        env.step({"av_0": np.array([np.nan])})
    with pytest.raises(ActionError, match="finite"):
        env.step({"av_0": np.array([np.inf])})
    with pytest.raises(ActionError, match="shape"):
        env.step({"av_0": np.zeros(3)})
    with pytest.raises(ActionError, match="no action"):
        env.step({})
    with pytest.raises(ActionError, match="'av_0' is 'fast', not a number"):
        env.step({"av_0": "fast"})
    with pytest.raises(ActionError, match=r"\['av_7'\], which are not live agents"):
        env.step({"av_0": np.zeros(1), "av_7": np.zeros(1)})
    with pytest.raises(ActionError, match="must be a dict"):
        env.step([0.0])
    _, _, _, _, infos = env.step({"av_0": np.array([100.0])})
    assert infos["av_0"]["a_plus"] == 3.0 and infos["av_0"]["a"] <= 3.0


def test_collision_ends_the_episode_with_a_finite_penalty(make_env):
    env = make_env("circle-v0", alpha=1.0)
    env.reset(seed=0)
    done, steps = False, 0
    while not done:
        _, r, term, trunc, infos = env.step({"av_0": np.array([3.0])})  # floor it
        steps += 1
        done = term["av_0"] or trunc["av_0"]
    assert term["av_0"] and not trunc["av_0"] and env.agents == []
    assert infos["av_0"]["collided"] and infos["av_0"]["n_collisions"] == 1
    assert env.last_collisions[0]["collider"] == "av_0"  # who hit whom: on the env
    assert np.isfinite(r["av_0"]) and r["av_0"] < env.config.collision_penalty + 1.0
    assert steps < 300


def test_sumo_guard_prevents_that_crash(make_env):
    env = make_env("circle-v0", alpha=1.0, sumo_guard=True)
    env.reset(seed=0)
    while env.agents:
        _, _, term, _, infos = env.step({"av_0": np.array([3.0])})
    assert not term["av_0"] and not infos["av_0"]["n_collisions"] and not env.last_collisions


@pytest.mark.parametrize("env_id", ["circle-v0", "cross-v0"])
def test_idm_episode_keeps_everyone_circulating(env_id, make_env):
    env = make_env(env_id)
    env.reset(seed=2)
    start = env.sim.odometers(env.vehicle_ids)
    while env.agents:
        _, _, term, _, infos = env.step({"av_0": np.zeros(1)})
    assert not term["av_0"] and infos["av_0"]["teleports"] == 0
    driven = env.sim.odometers(env.vehicle_ids) - start
    assert len(env.vehicle_ids) == env.config.n_vehicles
    assert driven.min() > 500.0  # every vehicle did laps in 300 s


def test_one_simulation_per_process_and_close_frees_it(make_env):
    a = make_env("circle-v0")
    a.reset(seed=0)
    b = make_env("cross-v0", sumo_backend="libsumo")
    with pytest.raises(SumoBusyError, match="one\\s+simulation per process"):
        b.reset(seed=0)
    a.close()
    b.reset(seed=0)
    assert b.agents == ["av_0"]


def test_env_pickles_before_and_after_reset(make_env):
    env = make_env("cross-v0", alpha=0.3)
    clone = pickle.loads(pickle.dumps(env))
    assert clone.config == env.config
    env.reset(seed=0)
    clone2 = pickle.loads(pickle.dumps(env))
    assert clone2.sim.running is False


def test_make_validates(make_env):
    with pytest.raises(ConfigError, match="unknown env id"):
        udssc_bench.make("highway-v0")
    with pytest.raises(ConfigError, match="unknown config key"):
        udssc_bench.make("circle", radius_m=3)
    with pytest.raises(ConfigError, match="alpha"):
        udssc_bench.make("cross", alpha=-1)
    with pytest.raises(ConfigError, match="do not fit"):
        make_env("circle-v0", n_humans=80).reset(seed=0)
    env = udssc_bench.parallel_env("circle", alpha=0.7)
    assert env.config.alpha == 0.7


@pytest.mark.parametrize("env_id, n", [("circle-v0", 1), ("udssc-v1", 4)])
def test_supersuit_vector_env_in_subprocesses(env_id, n):
    import supersuit as ss

    env = udssc_bench.make(env_id, **SHORT)
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    vec = ss.concat_vec_envs_v1(vec, 2, num_cpus=2, base_class="gymnasium")
    try:
        obs, _ = vec.reset(seed=0)
        assert obs.shape == (2 * n, 100, 100, 5)
        for _ in range(3):
            obs, rew, term, trunc, _ = vec.step(np.zeros((2 * n, 1), np.float32))
        assert obs.shape == (2 * n, 100, 100, 5) and rew.shape == (2 * n,)
        assert np.isfinite(rew).all()
    finally:
        vec.close()


@pytest.mark.slow
def test_many_resets_do_not_leak(make_env):
    import resource

    env = make_env("circle-v0", warmup_steps=0)
    for _ in range(100):
        env.reset(seed=0)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    for k in range(1000):
        env.reset(seed=k)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert (after - before) / 1024 < 30, f"RSS grew by {(after - before) / 1024:.1f} MiB"


def test_return_is_the_sum_over_0_1_s_steps_whatever_the_action_interval(make_env):
    def ret(interval):
        env = make_env("circle-v0", action_interval_s=interval, horizon_steps=400)
        env.reset(seed=11)
        total, n = 0.0, 0
        while env.agents:
            _, r, *_ = env.step({"av_0": np.zeros(1)})
            total += r["av_0"]
            n += 1
        env.close()
        return total, n

    r_fast, n_fast = ret(0.1)
    r_slow, n_slow = ret(1.0)
    assert (n_fast, n_slow) == (400, 40)
    assert r_fast == pytest.approx(r_slow, rel=1e-12)  # same dynamics, same noise stream


def test_raster_and_ring_are_configurable(make_env):
    env = make_env(
        "circle-v0",
        obs_radius_m=20.0,
        obs_px_per_m=1.5,
        obs_frames=3,
        ring_length_m=300.0,
        warmup_steps=0,
    )
    obs, _ = env.reset(seed=0)
    assert obs["av_0"].shape == (60, 60, 3) == env.observation_space("av_0").shape
    obs, *_ = env.step({"av_0": np.zeros(1)})
    assert (obs["av_0"] == EGO).any()


@pytest.mark.parametrize("kind", ["followerstopper", "pi"])
def test_reference_controllers_damp_the_circle_waves(kind, make_env):
    from udssc_bench.evaluation.rollout import run_episode, zero_policy
    from udssc_bench.references import ReferenceController

    env = make_env("circle-v0", alpha=1.0, action_interval_s=0.1)
    ref = run_episode(env, ReferenceController(env, kind), seed=0)
    idm = run_episode(env, zero_policy, seed=0, alpha=0.0)
    assert not ref.collided
    assert ref.episode_return > 1.2 * idm.episode_return


@pytest.mark.parametrize("env_id", SCENES)
def test_global_state_and_the_scene_from_above(env_id, make_env):
    env = make_env(env_id, render_mode="rgb_array", horizon_steps=300)
    env.reset(seed=1)
    env.step({a: np.zeros(1) for a in env.agents})
    s = env.state()
    assert env.state_space.contains(s)
    ids, aug, centres, _, heading = env.vehicle_states()
    n = len(ids)
    assert s[:n, 0].all() and not s[n:].any()  # present rows, then zero padding
    assert s[:n, 1].sum() == aug.sum() == len(env.agents)
    assert np.allclose(s[:n, 2:4], centres, atol=1e-3)
    assert np.allclose(s[:n, 4], env.speeds, atol=1e-5)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert (img == [230, 40, 40]).all(axis=-1).sum() >= 10 * len(env.agents)  # agents in red
    assert (img == [235, 235, 235]).all(axis=-1).any()  # humans
    with pytest.raises(ConfigError, match="rgb_array"):
        udssc_bench.make(env_id, render_mode="human")


def test_render_without_a_render_mode_returns_nothing(make_env):
    env = make_env("circle-v0")
    env.reset(seed=0)
    assert env.render() is None


def test_cross_skips_the_junction_foe_query_only_where_sumo_has_no_foes(make_env):
    """Cross asks SUMO for junction foes only near its centre (``_may_meet_foes``): wherever
    it would skip, SUMO's answer is empty, so the skip never changes a₀; and it does skip."""
    env = make_env("cross-v0", n_agents=3)
    skipped = asked_with_foes = 0
    for seed in range(2):
        env.reset(seed=seed)
        while env.agents:
            for i in env.view.agent_rows.tolist():
                foes = env.sim.junction_foes(env.view.ids[i], 50.0)
                if not env._may_meet_foes(i, 50.0):
                    skipped += 1
                    assert foes == [], (seed, env.sim_steps, i)
                elif foes:
                    asked_with_foes += 1
            env.step({a: np.zeros(1, np.float32) for a in env.agents})
    assert skipped > 300 and asked_with_foes > 600


def test_scenes_override_only_the_scene_protocol():
    """Scenes change the base env through the hooks of udssc_bench.envs.scene and nothing else;
    every hook listed there has its documented default."""
    from udssc_bench.envs.base import TrafficEnv
    from udssc_bench.envs.scene import SCENE_HOOKS, SceneHooks
    from udssc_bench.registry import ENVS

    defaults = {n for n, v in vars(SceneHooks).items() if callable(v) or isinstance(v, classmethod)}
    assert defaults == set(SCENE_HOOKS)
    allowed = {*SCENE_HOOKS, "config_class", "network_name", "lane_change_mode", "has_junctions",
               "zipper_junctions"}  # fmt: skip
    allowed.add("metadata")
    base = {n for n in dir(TrafficEnv) if not n.startswith("__")}  # dunders: Python's own
    for env_cls in ENVS.values():
        for klass in env_cls.__mro__[: env_cls.__mro__.index(TrafficEnv)]:
            overridden = {n for n in vars(klass) if n in base} - allowed
            assert not overridden, f"{klass.__name__} overrides {sorted(overridden)} of the base"


def test_the_view_shows_what_the_env_reports(make_env):
    """env.view (what observations and tools read) agrees with the infos and SUMO's state."""
    env = make_env("cross-v0", horizon_steps=30, warmup_steps=0)
    env.reset(seed=4)
    view = env.view
    assert view.last_follow is None and list(view.ids) == list(env.vehicle_ids)
    assert view.agents == ["av_0"] and view.ids[int(view.agent_rows[0])] == "av_0"
    _, _, _, _, infos = env.step({"av_0": np.array([1.0], np.float32)})
    assert env.view is view  # one view for the env's life
    rec = view.records
    assert (
        rec.a_plus[0] == 1.0 and rec.a0[0] == infos["av_0"]["a0"] and rec.a[0] == infos["av_0"]["a"]
    )
    assert np.array_equal(view.speeds, env.sim.speeds(list(view.ids)))
    follow = view.last_follow
    assert follow is not None and follow.v.shape == follow.gap.shape == (len(view.ids),)
    assert view.clock == view.config.warmup_steps + env.sim_steps  # SUMO steps the env drove
    assert {f"reward_{k}" for k in view.terms} <= set(infos["av_0"])
    frames = view.draw_frames()
    assert frames.shape == (1, *env.observation_type.frame_shape)


def test_fuel_comes_from_sumos_emission_model_and_parking_wastes_it(make_env):
    """fuel_g_per_km is SUMO's rate summed over the vehicles and divided by their distance: a
    plausible car figure under IDM, the same for the same seed, higher per km when the augmented
    vehicle parks the ring (everyone idles behind it)."""

    def fuel(policy_accel):
        env = make_env("circle-v0", alpha=1.0, horizon_steps=1200)
        env.reset(seed=2)
        while env.agents:
            env.step({a: np.full(1, policy_accel, np.float32) for a in env.agents})
        return env.episode_metrics()["fuel_g_per_km"]

    idm_like = fuel(0.0)  # α = 1 with a₊ = 0: the vehicle coasts at its speed
    assert 20 < idm_like < 400 and fuel(0.0) == idm_like
    assert fuel(-5.0) > idm_like  # parked: idling with little distance
