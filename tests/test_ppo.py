"""Shared-parameter PPO on TorchRL, end to end on the real SUMO (the ``ppo`` extra)."""

import json

import numpy as np
import pytest

pytest.importorskip("torchrl")

from ppo_args import SMALL  # noqa: E402

from udssc_bench.cli import main  # noqa: E402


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
    verdict = json.loads((out / "verdict.json").read_text())  # PPO ends with a verdict too
    assert verdict["nominal"] == res["verdict"]["nominal"]
    assert verdict["seeds"] == [700_000, 700_001] and set(verdict) >= {"nominal", "twin"}
    assert len(verdict["nominal"]["gain"]["ci95"]) == 2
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


def test_ppo_refuses_ray(capsys):
    assert main(["train", "--algo", "ppo", "--backend", "ray", *SMALL]) == 2
    assert "drop --backend" in capsys.readouterr().err


def test_only_the_present_agents_steps_enter_the_loss():
    # open traffic: the padded agents that were not there observed zeros and acted for nothing
    import torch
    from tensordict import TensorDict

    from udssc_bench.ppo.train import present_steps

    t, a = 4, 3
    present = torch.tensor([[1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1]], dtype=torch.float32)
    obs = torch.arange(t * a * 2, dtype=torch.float32).reshape(t, a, 2)
    group = TensorDict(
        {"observation": obs, "info": TensorDict({"present": present}, [t, a])}, [t, a]
    )
    adv = torch.arange(t * a, dtype=torch.float32).reshape(t, a, 1)
    batch = TensorDict({"av": group, "advantage": adv, "value_target": -adv}, [t])
    steps = present_steps(batch, "av")
    assert steps.batch_size == torch.Size([6])
    mask = present > 0.5
    assert torch.equal(steps["av", "observation"], obs[mask])
    assert torch.equal(steps["advantage"], adv[mask]) and torch.equal(
        steps["value_target"], -adv[mask]
    )
    closed = TensorDict({"av": TensorDict({"observation": obs}, [t, a]), "advantage": adv}, [t])
    assert present_steps(closed, "av") is None  # a fixed agent set: every agent-step counts


def test_ppo_trains_on_an_open_scene_whose_agents_come_and_go(tmp_path):
    out = tmp_path / "rb"
    argv = ["train", "--algo", "ppo", "--env", "udssc-roundabout", "--observation", "state",
            "--horizon-steps", "600", "--iterations", "1", "--ppo-frames-per-batch", "120",
            "--workers", "1", "--no-verdict", "--eval-episodes", "1",
            "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    row = json.loads((out / "metrics.jsonl").read_text().splitlines()[-1])
    assert row["iteration"] == 1 and np.isfinite(row["loss_critic"])
    assert (out / "policy.safetensors").exists()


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


def test_ppo_starts_its_actor_from_an_init_policy_of_the_same_network(tmp_path, capsys):
    """--init-policy: the actor begins at the file's θ (at a vanishing learning rate it ends
    there bit for bit); a file of another network is refused in one line before training."""
    from udssc_bench.evaluation.policies import load_policy
    from udssc_bench.nets import initial_parameters, policy_config_for
    from udssc_bench.registry import config_class
    from udssc_bench.runs import write_policy_file

    cfg = policy_config_for(config_class("circle-v0").from_kwargs(observation="state"))
    theta = initial_parameters(cfg, 7) + np.float32(0.25)
    start = tmp_path / "clone.safetensors"
    write_policy_file(start, theta, {"policy_config": cfg.to_dict()})
    out = tmp_path / "run"

    def args(folder):
        return ["train", "--algo", "ppo", "--iterations", "1", "--out", str(folder), *SMALL]

    assert main([*args(out), "--init-policy", str(start), "--ppo-lr", "1e-30"]) == 0
    capsys.readouterr()
    policy, meta = load_policy(out / "policy.safetensors")
    assert np.array_equal(policy.get_flat(), theta)
    assert meta["train_config"]["init_policy"] == str(start)
    raster = policy_config_for(config_class("circle-v0").from_kwargs())
    other = tmp_path / "raster.safetensors"
    write_policy_file(other, initial_parameters(raster, 0), {"policy_config": raster.to_dict()})
    assert main([*args(tmp_path / "run2"), "--init-policy", str(other)]) == 2
    err = capsys.readouterr().err.strip()
    assert "differs from this run's in" in err and "\n" not in err
    assert not (tmp_path / "run2").exists()


def test_ppo_lagrangian_prices_the_cost_by_a_dual_step_and_resumes_its_multiplier(tmp_path, capsys):
    # conflicts counted below a 30 s time to collision, so a fresh actor pays a cost every
    # batch; the multiplier takes λ ← max(0, λ + η·(mean episode cost − d)) after each one
    out = tmp_path / "lagrange"
    lag = ["--ppo-cost-limit", "1.0", "--ppo-lagrange-lr", "0.5", "--reward-conflict-ttc-s", "30"]
    cmd = ["train", "--algo", "ppo", "--out", str(out), "--no-verdict", *SMALL, *lag]
    assert main([*cmd, "--iterations", "2"]) == 0
    assert main([*cmd, "--iterations", "3", "--resume"]) == 0
    capsys.readouterr()
    rows = [json.loads(x) for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2, 3]
    assert rows[0]["lagrange"] == 0.0 and all(r["mean_cost"] > 1.0 for r in rows)
    for before, after in zip(rows, rows[1:], strict=False):  # the third from the checkpoint
        want = max(0.0, before["lagrange"] + 0.5 * (before["mean_cost"] - 1.0))
        assert after["lagrange"] == pytest.approx(want)
    assert rows[2]["lagrange"] > rows[1]["lagrange"] > 0
