"""Shared-parameter PPO on TorchRL, end to end on the real SUMO (the ``ppo`` extra)."""

import json

import numpy as np
import pytest

pytest.importorskip("torchrl")

from udssc_bench.cli import main  # noqa: E402

SMALL = [
    "--env",
    "circle",
    "--observation",
    "state",
    "--horizon-steps",
    "300",
    "--ppo-frames-per-batch",
    "120",
    "--ppo-minibatch",
    "60",
    "--ppo-epochs",
    "2",
    "--eval-episodes",
    "2",
    "--checkpoint-every",
    "1",
    "--json",
]


def test_ppo_trains_resumes_and_leaves_a_policy_every_tool_takes(tmp_path, capsys):
    from udssc_bench.evaluation.policies import load_policy

    out = tmp_path / "run"
    assert main(["train", "--algo", "ppo", "--iterations", "2", "--out", str(out), *SMALL]) == 0
    capsys.readouterr()
    rows = [json.loads(x) for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2] and all(r["episodes"] == 4 for r in rows)
    assert (out / "checkpoints" / "iter_00002.safetensors").exists()
    assert (
        main(["train", "--algo", "ppo", "--iterations", "3", "--out", str(out), "--resume", *SMALL])
        == 0
    )
    res = json.loads(capsys.readouterr().out)
    rows = [json.loads(x) for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2, 3]
    assert len(res["evaluation"]["policy_returns"]) == 2
    policy, meta = load_policy(out / "policy.safetensors")
    assert meta["algo"] == "ppo" and policy.cfg.kind == "mlp"
    a = policy.act({"av_0": np.zeros(21, np.float32)})["av_0"]
    assert a.shape == (1,) and -5.0 <= a[0] <= 3.0
    assert (
        main(
            [
                "evaluate",
                "--env",
                "circle",
                "--observation",
                "state",
                "--policy",
                str(out / "policy.safetensors"),
                "--episodes",
                "1",
                "--horizon-steps",
                "300",
            ]
        )
        == 0
    )


def test_unit_actions_map_like_the_networks_squash(make_env):
    from udssc_bench.ppo.train import unit_actions

    env = unit_actions(make_env("circle-v0", alpha=1.0))
    assert env.action_space("av_0").low[0] == -1.0 and env.action_space("av_0").high[0] == 1.0
    env.reset(seed=0)
    *_, infos = env.step({"av_0": np.array([0.5])})
    assert infos["av_0"]["a_plus"] == pytest.approx(1.5)  # 3 · 0.5
    *_, infos = env.step({"av_0": np.array([-0.5])})
    assert infos["av_0"]["a_plus"] == pytest.approx(-2.5)  # 5 · 0.5


def test_ppo_refuses_ray_and_open_traffic(capsys):
    assert main(["train", "--algo", "ppo", "--backend", "ray", *SMALL]) == 2
    assert "drop --backend" in capsys.readouterr().err
    assert (
        main(
            [
                "train",
                "--algo",
                "ppo",
                "--env",
                "udssc-v1",
                "--traffic",
                "open",
                "--iterations",
                "1",
            ]
        )
        == 2
    )
    assert "fixed agent set" in capsys.readouterr().err


def test_torchrl_logs_to_stderr_so_json_output_stays_parseable():
    import logging
    import sys

    import torchrl  # noqa: F401  (installs its stdout handler at import)

    from udssc_bench.ppo.train import quiet_torchrl

    quiet_torchrl()
    log = logging.getLogger("torchrl")
    streams = [h.stream for h in log.handlers if type(h) is logging.StreamHandler]
    assert streams and all(s is sys.__stderr__ for s in streams)
    assert not log.isEnabledFor(logging.INFO)
