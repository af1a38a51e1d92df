"""The run layer every trainer uses (udssc_bench.runs): the resume guard, metrics, checkpoints
with the trainer's own keys, policy files; and ES's start from a policy file. No SUMO."""

import json
from pathlib import Path

import numpy as np
import pytest

from udssc_bench.evaluation.policies import PolicyFileError, load_policy
from udssc_bench.nets import PolicyConfig, initial_parameters
from udssc_bench.runs import CheckpointError, RunFolder, load, write_policy_file

REPO = Path(__file__).resolve().parent.parent


def test_a_run_folder_refuses_another_run_unless_resumed(tmp_path):
    run = RunFolder(tmp_path / "r")
    run.claim(resume=False)  # new: fine, and created
    assert run.path.is_dir()
    run.write_metrics([{"iteration": 1, "mean_return": 2.5}])
    with pytest.raises(FileExistsError, match="pass --resume, or a new --out"):
        RunFolder(tmp_path / "r").claim(resume=False)
    RunFolder(tmp_path / "r").claim(resume=True)
    assert RunFolder(tmp_path / "r").read_metrics() == [{"iteration": 1, "mean_return": 2.5}]
    assert RunFolder(tmp_path / "empty").read_metrics() == []


def test_checkpoints_keep_the_trainers_keys_and_the_newest_good_one_wins(tmp_path):
    run = RunFolder(tmp_path)
    theta = np.arange(4, dtype=np.float32)
    run.checkpoint(1, {"theta": theta, "critic": np.ones(2, np.float32)}, {"x": 1})
    run.checkpoint(2, {"theta": theta + 1, "critic": np.ones(2, np.float32)}, {"x": 1})
    (run.checkpoints / "iter_00003.safetensors").write_bytes(b"torn")
    path, tensors, bad = run.latest(("theta", "critic"), 4)
    assert path.name == "iter_00002.safetensors" and np.array_equal(tensors["theta"], theta + 1)
    assert [p.name for p, _ in bad] == ["iter_00003.safetensors"]
    assert load(path)[1] == {"x": 1, "iteration": 2}
    with pytest.raises(CheckpointError):
        run.latest(("theta", "adam_m"), 4)  # no checkpoint holds ES's keys


def test_policy_files_need_their_network_and_load_back(tmp_path):
    cfg = PolicyConfig()
    theta = initial_parameters(cfg, 5)
    with pytest.raises(ValueError, match="policy_config"):
        write_policy_file(tmp_path / "p.safetensors", theta, {})
    run = RunFolder(tmp_path)
    path = run.write_policy(theta, {"policy_config": cfg.to_dict(), "iteration": 3})
    policy, meta = load_policy(path)
    assert np.array_equal(policy.get_flat(), theta) and meta["iteration"] == 3


def test_the_idm_entry_writer_reproduces_the_committed_files(tmp_path):
    from udssc_bench.scoring.baselines import write_idm

    folder = write_idm(tmp_path)
    committed = REPO / "baselines" / "submissions" / "idm"
    names = sorted(p.name for p in committed.iterdir())
    assert names == sorted(p.name for p in folder.iterdir())
    for name in names:
        assert (folder / name).read_bytes() == (committed / name).read_bytes(), name


def test_es_starts_from_a_policy_file_of_the_same_network_only(tmp_path):
    from udssc_bench.nets import policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.runs import init_theta

    env_cfg = config_class("circle-v0").from_kwargs(observation="state")
    mine = policy_config_for(env_cfg)
    theta = initial_parameters(mine, 9) + np.float32(0.5)
    path = tmp_path / "start.safetensors"
    write_policy_file(path, theta, {"policy_config": mine.to_dict()})
    assert np.array_equal(init_theta(path, mine), theta)
    raster = policy_config_for(config_class("circle-v0").from_kwargs())
    with pytest.raises(PolicyFileError, match="differs from this run's in"):
        init_theta(path, raster)
    meta = json.loads(path.with_suffix(".json").read_text())
    assert PolicyConfig.from_dict(meta["policy_config"]) == mine


def test_an_entry_names_its_files_by_scene_unless_two_tracks_of_a_scene_differ(tmp_path):
    """write_entry: one export per distinct policy; the two state tracks of the city given two
    policies get a file each (a shared name would score one track with the other's policy)."""
    from udssc_bench.nets import policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.scoring.baselines import write_entry
    from udssc_bench.scoring.submission import load_submission

    cfg = policy_config_for(config_class("udssc-v2").from_kwargs(observation="state"))
    paths = []
    for k in range(2):
        path = tmp_path / f"p{k}.safetensors"
        theta = initial_parameters(cfg, k)
        write_policy_file(
            path, theta, {"policy_config": cfg.to_dict(), "env_config": {"alpha": 0.3}}
        )
        paths.append(path)
    circle = policy_config_for(config_class("circle-v0").from_kwargs(observation="state"))
    write_policy_file(
        tmp_path / "c.safetensors",
        initial_parameters(circle, 2),
        {"policy_config": circle.to_dict(), "env_config": {"alpha": 0.7}},
    )
    policies = {
        "udssc-state-v2": paths[0],
        "udssc-highshare-state-v2": paths[1],
        "circle-state-v0": tmp_path / "c.safetensors",
    }
    folder = write_entry(tmp_path / "subs", policies, "mine", "a test entry")
    sub = load_submission(folder, tuple(policies))
    names = {tid: t.policy.name for tid, t in sub.tracks.items()}
    assert names == {
        "udssc-state-v2": "udssc-state-v2.onnx",
        "udssc-highshare-state-v2": "udssc-highshare-state-v2.onnx",
        "circle-state-v0": "circle-state.onnx",
    }
    assert sub.tracks["circle-state-v0"].alpha == 0.7 and sub.tracks["udssc-state-v2"].alpha == 0.3
    hashes = sub.hashes()
    assert hashes["udssc-state-v2.onnx"] != hashes["udssc-highshare-state-v2.onnx"]
    same = write_entry(tmp_path / "subs2", {t: paths[0] for t in list(policies)[:2]}, "two", "x")
    assert {t.policy.name for t in load_submission(same, tuple(policies)).tracks.values()} == {
        "udssc-state.onnx"
    }


def test_an_entry_declares_its_shield_on_every_track_it_enters(tmp_path):
    from udssc_bench.nets import policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.scoring.baselines import write_entry
    from udssc_bench.scoring.submission import load_submission

    cfg = policy_config_for(config_class("circle-v0").from_kwargs(observation="state"))
    path = tmp_path / "c.safetensors"
    meta = {"policy_config": cfg.to_dict(), "env_config": {"alpha": 0.7}}
    write_policy_file(path, initial_parameters(cfg, 1), meta)
    tracks = ("circle-state-v0", "cross-7agents-state-v0")
    folder = write_entry(tmp_path / "subs", dict.fromkeys(tracks, path), "safe", "x", "ttc")
    sub = load_submission(folder, tracks)
    assert {t: e.shield for t, e in sub.tracks.items()} == dict.fromkeys(tracks, "ttc")
    plain = write_entry(tmp_path / "subs", {tracks[0]: path}, "plain", "x")
    assert load_submission(plain, tracks).tracks[tracks[0]].shield == "none"
