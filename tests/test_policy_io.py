"""Policy files are loaded without unpickling anything; bad files give clear errors."""

import json
import pickle

import numpy as np
import pytest
from safetensors.numpy import save_file

from udssc_bench.evaluation.policies import PolicyFileError, load_policy
from udssc_bench.nets import CNNPolicy, PolicyConfig, initial_parameters


class Boom:
    def __reduce__(self):
        return (exec, ("raise SystemExit('pickle executed')",))


@pytest.mark.parametrize("suffix", [".pt", ".pth", ".pkl", ".ckpt"])
def test_pickle_files_are_refused_before_reading(tmp_path, suffix):
    path = tmp_path / f"policy{suffix}"
    path.write_bytes(pickle.dumps(Boom()))
    with pytest.raises(PolicyFileError, match="pickle-based files are refused"):
        load_policy(path)


def test_corrupt_and_incomplete_files(tmp_path):
    bad = tmp_path / "bad.safetensors"
    bad.write_bytes(b"\x00" * 64)
    with pytest.raises(PolicyFileError, match="not a valid safetensors"):
        load_policy(bad)
    wrong = tmp_path / "wrong.safetensors"
    save_file({"weights": np.zeros(3, np.float32)}, str(wrong))
    with pytest.raises(PolicyFileError, match="no 'theta'"):
        load_policy(wrong)
    short = tmp_path / "short.safetensors"
    save_file({"theta": np.zeros(10, np.float32)}, str(short))
    with pytest.raises(PolicyFileError, match="shape"):
        load_policy(short)
    with pytest.raises(PolicyFileError, match="unknown policy format"):
        load_policy(tmp_path / "policy.h5")
    with pytest.raises(PolicyFileError, match="no policy file"):
        load_policy(tmp_path / "missing.safetensors")


def test_round_trip(tmp_path):
    cfg = PolicyConfig()
    theta = initial_parameters(cfg, 5)
    path = tmp_path / "policy.safetensors"
    save_file({"theta": theta}, str(path))
    path.with_suffix(".json").write_text(json.dumps({"policy_config": cfg.to_dict()}))
    policy, meta = load_policy(path)
    assert np.array_equal(policy.get_flat(), theta)
    assert PolicyConfig.from_dict(meta["policy_config"]) == cfg  # JSON lists back to tuples
    assert isinstance(policy, CNNPolicy)


def test_networks_follow_the_observation_space_and_old_files_still_load(tmp_path):
    from gymnasium import spaces

    from udssc_bench.nets import MLPPolicy, build_policy

    vec = PolicyConfig.for_space(spaces.Box(-30.0, 30.0, (21,), np.float32), -5.0, 3.0)
    assert vec.kind == "mlp" and vec.input_divisor == (30.0,) * 21
    mlp = build_policy(vec)
    assert isinstance(mlp, MLPPolicy) and mlp.n_params == 21 * 64 + 64 + 64 * 64 + 64 + 65
    out = mlp.act({"a": np.full(21, 29.0, np.float32)})["a"]
    assert out.shape == (1,) and -5.0 <= out[0] <= 3.0
    grid = PolicyConfig.for_space(spaces.Box(0.0, 1.0, (25, 25, 3), np.float32), -5.0, 3.0)
    assert grid.kind == "cnn" and grid.input_divisor == (1.0,)
    cnn = build_policy(grid)
    cnn.set_flat(np.zeros(cnn.n_params, np.float32))  # zero weights: a zero correction
    assert cnn.act({"a": np.ones((25, 25, 3), np.float32)})["a"][0] == 0.0
    legacy = PolicyConfig.from_dict({"obs_size_px": 60, "obs_frames": 3})
    assert legacy.obs_shape == (60, 60, 3) and legacy.kind == "cnn"
