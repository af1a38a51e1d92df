import pytest

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.circle import CircleConfig
from udssc_bench.envs.cross import CrossConfig


def test_defaults_follow_the_seed():
    c, x = CircleConfig(), CrossConfig()
    assert (c.n_humans, c.n_agents, c.warmup_steps, c.horizon_steps) == (21, 1, 250, 3000)
    assert (x.n_humans, x.n_agents, x.warmup_steps) == (13, 1, 0)
    assert c.sim_steps_per_action == 10 and c.sim_steps_per_frame == 10
    assert c.obs_size_px == 100


def test_unknown_key_is_refused_with_the_valid_keys():
    with pytest.raises(ConfigError, match="unknown config key.*alhpa.*valid keys"):
        CircleConfig.from_kwargs(alhpa=0.5)


@pytest.mark.parametrize("alpha", [-0.1, 1.01, float("nan")])
def test_alpha_outside_unit_interval_is_refused(alpha):
    with pytest.raises(ConfigError):
        EnvConfig(alpha=alpha)


def test_intervals_must_be_whole_multiples_of_the_step():
    with pytest.raises(ConfigError, match="whole multiple"):
        EnvConfig(action_interval_s=0.25)
    assert EnvConfig(action_interval_s=0.1).sim_steps_per_action == 1


def test_replace_validates_and_keeps_other_fields():
    c = CircleConfig(ring_length_m=300.0)
    d = c.replace(alpha=0.7)
    assert d.alpha == 0.7 and d.ring_length_m == 300.0
    with pytest.raises(ConfigError):
        c.replace(alpha=2.0)
    with pytest.raises(ConfigError, match="unknown"):
        c.replace(radius=3)


def test_bad_ranges():
    with pytest.raises(ConfigError):
        EnvConfig(n_agents=0)
    with pytest.raises(ConfigError):
        EnvConfig(accel_min_mps2=1.0)
    with pytest.raises(ConfigError):
        CircleConfig(ring_length_m=10.0)


def test_key_value_overrides_read_json_values_and_name_a_bad_item():
    from udssc_bench.config import parse_overrides

    got = parse_overrides(["n_agents=7", "alpha=0.7", "shield=ttc", "sumo_guard=false", "a=b=c"])
    assert got == {"n_agents": 7, "alpha": 0.7, "shield": "ttc", "sumo_guard": False, "a": "b=c"}
    assert isinstance(got["n_agents"], int)
    for bad in ("n_agents", "=7"):
        with pytest.raises(ConfigError, match="give KEY=VALUE"):
            parse_overrides([bad])
