"""Where ``udssc-bench train`` starts when no flag says (udssc_bench.warmstart): pure logic and
the shipped files; no SUMO."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

from udssc_bench.cli import build_parser
from udssc_bench.cli.train import _say_start, ppo_config_from_args, train_config_from_args
from udssc_bench.warmstart import WARMSTARTS, is_shipped

ROOT = Path(__file__).resolve().parents[1]


def _start(*argv: str) -> tuple[float, str | None]:
    tc = train_config_from_args(build_parser().parse_args(["train", *argv]))
    return tc.env_config["alpha"], tc.init_policy and Path(tc.init_policy).name


@pytest.mark.parametrize(
    ("argv", "alpha", "start"),
    [
        (["--env", "udssc"], 0.3, "udssc-v2-raster-dagger-es.safetensors"),
        (
            ["--env", "udssc-v2", "--observation", "state"],
            0.3,
            "udssc-v2-state-fs-clone.safetensors",
        ),
        (["--env", "udssc", "--init-policy", "none"], 0.3, None),
        (["--env", "udssc", "--alpha", "0.7"], 0.7, "udssc-v2-raster-dagger-es.safetensors"),
        (["--env", "udssc", "--observation", "grid"], 0.3, None),  # no clone of that network
        (["--env", "udssc", "--obs-frames", "3"], 0.3, None),  # another raster stack
        (["--env", "udssc-v1"], 0.7, None),
        (["--env", "circle"], 0.7, None),
        (["--env", "circle", "--init-policy", "p.safetensors"], 0.7, "p.safetensors"),
    ],
)
def test_training_starts_where_the_scene_says(argv, alpha, start):
    assert _start(*argv) == (alpha, start)


def test_ppo_starts_from_the_same_clone():
    cfg = ppo_config_from_args(
        build_parser().parse_args(["train", "--algo", "ppo", "--env", "udssc"])
    )
    assert cfg.env_config["alpha"] == 0.3 and is_shipped(cfg.init_policy)


def test_sweep_and_ablate_keep_the_seeded_start():
    parser = build_parser()
    for argv in (["sweep", "--env", "udssc"], ["ablate", "--env", "udssc", "--test", "antithetic"]):
        assert train_config_from_args(parser.parse_args(argv)).init_policy is None


@pytest.mark.parametrize(
    ("observation", "name", "committed"),
    [
        ("raster", "dagger-es", "imitation/distill-es-city-raster-over6-randomized"),
        ("state", "fs-clone", "imitation/fs-state-u6"),
    ],
)
def test_shipped_starts_are_the_committed_ones_and_fit_the_default_network(
    observation, name, committed
):
    """The shipped file is byte for byte the committed policy (the raster one is dagger-es's
    leaderboard entry), and it loads into the network a default run on udssc-v2 builds."""
    from safetensors.numpy import load_file

    from udssc_bench.envs.udssc_v2 import UDSSCConfigV2
    from udssc_bench.nets import policy_config_for
    from udssc_bench.runs import init_theta

    shipped = WARMSTARTS / f"udssc-v2-{observation}-{name}.safetensors"
    committed = ROOT / "baselines" / committed / "policy.safetensors"
    digest = [hashlib.sha256(p.read_bytes()).hexdigest() for p in (shipped, committed)]
    assert digest[0] == digest[1]
    theta = init_theta(shipped, policy_config_for(UDSSCConfigV2(observation=observation)))
    np.testing.assert_array_equal(theta, load_file(str(shipped))["theta"])


def test_a_shipped_start_is_announced(capsys):
    tc = train_config_from_args(build_parser().parse_args(["train", "--env", "udssc"]))
    _say_start(tc)
    err = capsys.readouterr().err
    assert "udssc-v2-raster-dagger-es.safetensors" in err and "--init-policy none" in err
    assert "trains behind shield=ttc" in err and "--shield none" in err
    _say_start(train_config_from_args(build_parser().parse_args(["train", "--env", "circle"])))
    assert capsys.readouterr().err == ""


@pytest.mark.parametrize(
    ("argv", "shield"),
    [
        (["train", "--env", "udssc"], "ttc"),  # the city trains behind the ttc shield
        (["train", "--env", "udssc", "--shield", "none"], "none"),
        (["train", "--env", "udssc", "--shield", "gipps"], "gipps"),
        (["train", "--algo", "ppo", "--env", "udssc"], "ttc"),
        (["train", "--env", "circle"], None),  # the env's own default: none
        (["sweep", "--env", "udssc"], None),
    ],
)
def test_the_city_trains_behind_a_shield_unless_told(argv, shield):
    args = build_parser().parse_args(argv)
    make = ppo_config_from_args if "ppo" in argv else train_config_from_args
    cfg = make(args)
    assert cfg.env_config.get("shield") == shield


def test_a_resumed_city_run_keeps_the_shield_it_started_with(tmp_path):
    import json

    run = tmp_path / "run"
    run.mkdir()
    config = {"train_config": {"env_config": {"alpha": 0.3, "n_agents": 4}}}  # before shields
    (run / "config.json").write_text(json.dumps(config))
    argv = ["train", "--env", "udssc", "--resume", "--out", str(run)]
    cfg = train_config_from_args(build_parser().parse_args(argv))
    assert cfg.env_config["shield"] == "none"
    config["train_config"]["env_config"]["shield"] = "gipps"
    (run / "config.json").write_text(json.dumps(config))
    assert train_config_from_args(build_parser().parse_args(argv)).env_config["shield"] == "gipps"
    fresh = ["train", "--env", "udssc", "--resume", "--out", str(tmp_path / "new")]
    assert train_config_from_args(build_parser().parse_args(fresh)).env_config["shield"] == "ttc"
