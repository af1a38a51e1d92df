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
    assert np.array_equal(policy.get_flat(), theta) and meta["policy_config"] == cfg.to_dict()
    assert isinstance(policy, CNNPolicy)
