"""The libraries users train with, on the raw envs and their stock wrappers (no adapter of ours):
TorchRL's ``PettingZooWrapper``, RLlib's ``ParallelPettingZooEnv``, SuperSuit → Stable-Baselines3,
the Gymnasium face with ``check_env`` and SB3, and every snippet of the README and of the guide
"Use it from your library" (``docs/guides/libraries.md``), run as it stands there."""

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import udssc_bench
from udssc_bench.observations import OBSERVATIONS
from udssc_bench.registry import ENVS

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *(ROOT / "docs" / "guides" / n for n in ("python.md", "libraries.md"))]


def snippets() -> dict[str, str]:
    """The marked snippets of the README and the library guide: ``<!-- snippet: NAME -->`` and
    the python block after it (names unique across both)."""
    found = []
    for page in PAGES:
        text = page.read_text()
        found += re.findall(r"<!-- snippet: ([\w-]+) -->\s*```python\n(.*?)```", text, re.S)
    names = [name for name, _ in found]
    assert len(names) == len(set(names)), names
    return dict(found)


def test_the_readme_and_the_guide_have_every_library_snippet():
    assert set(snippets()) == {
        "readme-loop",
        "readme-supersuit",
        "guide-loop",
        "torchrl",
        "rllib",
        "sb3-gymnasium",
        "sb3-supersuit",
        "loop",
        "perturb",
    }


@pytest.mark.parametrize(
    "name",
    [
        "readme-loop",
        "readme-supersuit",
        "guide-loop",
        "torchrl",
        "sb3-gymnasium",
        "sb3-supersuit",
        "loop",
        "perturb",
        pytest.param("rllib", marks=pytest.mark.slow),
    ],
)
def test_readme_snippet_runs_as_written(name, tmp_path):
    proc = subprocess.run(
        [sys.executable, "-c", snippets()[name]],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    last = proc.stdout.strip().splitlines()[-1]
    assert re.search(r"\d", last), proc.stdout  # each snippet prints what it measured


# TorchRL --------------------------------------------------------------------------------------
OPEN = tuple(e for e in ENVS if udssc_bench.make(e).open_traffic())
"""scenes whose default is open traffic: TorchRL's stock wrapper takes a fixed agent set, so
they go through pad_agents (below)"""


@pytest.mark.parametrize("env_id", [e for e in ENVS if e not in OPEN])
@pytest.mark.parametrize("observation", list(OBSERVATIONS))
def test_torchrl_stock_wrapper_takes_every_env(env_id, observation):
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import check_env_specs

    raw = udssc_bench.make(env_id, observation=observation, horizon_steps=200)
    env = PettingZooWrapper(
        env=raw, categorical_actions=False, use_mask=False, done_on_any=True, seed=0
    )
    try:
        check_env_specs(env)
        group = next(iter(env.group_map))
        assert group == "av" and len(env.group_map[group]) == raw.config.n_agents
        rollout = env.rollout(1000)  # the whole episode: 200 steps of 0.1 s = 20 env steps
        assert rollout.shape[0] == 20 and rollout["next", "done"][-1].all()
        info = rollout["next", "av", "info"]
        terms = sum(info[f"reward_{t}"] for t in ("speed", "dispersion", "conflict", "collision"))
        assert np.allclose(
            terms.numpy(), rollout["next", "av", "reward"].squeeze(-1).numpy(), atol=1e-4
        )  # the reward terms add up to the reward
    finally:
        env.close()


@pytest.mark.parametrize(
    ("env_id", "config", "most"),
    [("udssc-v1", {"traffic": "open", "horizon_steps": 900}, 4),
     ("merge-v0", {"horizon_steps": 1200}, 2),
     ("udssc-roundabout-v0", {"horizon_steps": 1500}, 2),
     ("bottleneck-v0", {"horizon_steps": 1500}, 2)],
)  # fmt: skip
def test_torchrl_takes_open_traffic_padded(env_id, config, most):
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import check_env_specs

    from udssc_bench.wrappers import pad_agents

    raw = udssc_bench.make(env_id, observation="state", **config)
    env = PettingZooWrapper(
        env=pad_agents(raw), categorical_actions=False, use_mask=False, done_on_any=True, seed=0
    )
    try:
        check_env_specs(env)
        present = env.rollout(200)["next", "av", "info", "present"].sum(-1).flatten()
        assert present[0] == 1 and present.max() >= most  # agents enter one by one
    finally:
        env.close()


def test_torchrl_rollouts_repeat_after_one_seeded_reset():
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    def rewards() -> np.ndarray:
        env = PettingZooWrapper(
            env=udssc_bench.make("circle-v0", observation="state", horizon_steps=100),
            seed=7,
            categorical_actions=False,
            use_mask=False,
            done_on_any=True,
        )
        zero = env.full_action_spec.zero()
        out = [
            env.rollout(100, policy=lambda td: td.update(zero), break_when_any_done=False)[
                "next", "av", "reward"
            ].numpy()
            for _ in range(2)
        ]
        env.close()
        return np.concatenate(out)

    a, b = rewards(), rewards()
    assert np.array_equal(a, b)  # the second episode of each run is the seed stream's next one
    assert not np.array_equal(a[:20], a[20:40])  # and it is another episode


# Gymnasium and SB3 ----------------------------------------------------------------------------
@pytest.mark.parametrize("gym_id", ["udssc_bench/Circle-v0", "udssc_bench/Cross-v0"])
def test_gymnasium_face_passes_check_env(gym_id):
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make(gym_id, observation="state")
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


def _digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def test_gymnasium_face_plays_the_pettingzoo_episode_bit_for_bit():
    import gymnasium

    gym_env = gymnasium.make("udssc_bench/Cross-v0", alpha=0.2)
    pz = udssc_bench.make("cross-v0", alpha=0.2)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.5, (300, 1)).astype(np.float32)
    g_obs, _ = gym_env.reset(seed=3)
    p_obs, _ = pz.reset(seed=3)
    gs, ps = [g_obs], [p_obs["av_0"]]
    g_r, p_r = [], []
    for a in actions:
        o, r, term, trunc, _ = gym_env.step(a)
        gs.append(o)
        g_r.append(r)
        if term or trunc:
            break
    for a in actions:
        o, r, *_ = pz.step({"av_0": a})
        ps.append(o["av_0"])
        p_r.append(r["av_0"])
        if not pz.agents:
            break
    gym_env.close()
    pz.close()
    assert len(gs) == len(ps) > 100
    assert _digest(*gs) == _digest(*ps) and g_r == p_r


def test_sb3_trains_on_the_gymnasium_face_reproducibly():
    import gymnasium
    from stable_baselines3 import PPO

    def train() -> np.ndarray:
        env = gymnasium.make(
            "udssc_bench/Circle-v0", observation="state", alpha=0.7, horizon_steps=600
        )
        model = PPO("MlpPolicy", env, n_steps=60, batch_size=30, n_epochs=2, seed=0)
        before = model.policy.parameters_to_vector().copy()
        model.learn(120)
        env.close()
        after = model.policy.parameters_to_vector()
        assert not np.array_equal(before, after)  # it learned something
        return after

    assert np.array_equal(train(), train())  # seed=0: the same run twice


def test_sb3_trains_through_supersuit_on_the_city():
    import supersuit as ss
    from stable_baselines3 import PPO
    from stable_baselines3.common.utils import set_random_seed

    def train() -> np.ndarray:
        raw = udssc_bench.make("udssc", observation="state", alpha=0.7, horizon_steps=400)
        env = ss.concat_vec_envs_v1(
            ss.pettingzoo_env_to_vec_env_v1(raw), 1, base_class="stable_baselines3"
        )
        assert env.num_envs == 4  # one slot per agent
        set_random_seed(0)
        env.venv.reset(seed=0)
        model = PPO("MlpPolicy", env, n_steps=20, batch_size=40, n_epochs=1)
        model.learn(80)
        env.close()
        return model.policy.parameters_to_vector()

    assert np.array_equal(train(), train())


# RLlib ----------------------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.xdist_group("ray")  # one Ray instance at a time on the machine
def test_rllib_ppo_trains_on_the_stock_pettingzoo_wrapper():
    import ray
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
    from ray.tune.registry import register_env

    register_env(
        "udssc-test-cross", lambda cfg: ParallelPettingZooEnv(udssc_bench.make("cross-v0", **cfg))
    )
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)
    try:
        algo = (
            PPOConfig()
            .environment("udssc-test-cross", env_config={"observation": "state", "alpha": 0.7})
            .env_runners(num_env_runners=0)
            .training(train_batch_size_per_learner=300, minibatch_size=100, num_epochs=1)
            .multi_agent(policies={"shared"}, policy_mapping_fn=lambda a, *args, **kw: "shared")
            .debugging(seed=0)
            .build_algo()
        )
        steps = [algo.train()["env_runners"]["num_env_steps_sampled_lifetime"] for _ in range(2)]
        algo.stop()
    finally:
        ray.shutdown()
    assert steps == [300, 600]
