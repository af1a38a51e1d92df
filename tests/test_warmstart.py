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
        (["--env", "udssc"], 0.3, "udssc-v2-raster-fs-clone.safetensors"),
        (
            ["--env", "udssc-v2", "--observation", "state"],
            0.3,
            "udssc-v2-state-fs-clone.safetensors",
        ),
        (["--env", "udssc", "--init-policy", "none"], 0.3, None),
        (["--env", "udssc", "--alpha", "0.7"], 0.7, "udssc-v2-raster-fs-clone.safetensors"),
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


@pytest.mark.parametrize("observation", ["raster", "state"])
def test_shipped_clones_are_the_committed_ones_and_fit_the_default_network(observation):
    """The shipped file is byte for byte the clone in baselines/imitation/ that the README
    scores, and it loads into the network a default run on udssc-v2 builds."""
    from safetensors.numpy import load_file

    from udssc_bench.envs.udssc_v2 import UDSSCConfigV2
    from udssc_bench.nets import policy_config_for
    from udssc_bench.runs import init_theta

    shipped = WARMSTARTS / f"udssc-v2-{observation}-fs-clone.safetensors"
    committed = ROOT / "baselines" / "imitation" / f"fs-{observation}-u6" / "policy.safetensors"
    digest = [hashlib.sha256(p.read_bytes()).hexdigest() for p in (shipped, committed)]
    assert digest[0] == digest[1]
    theta = init_theta(shipped, policy_config_for(UDSSCConfigV2(observation=observation)))
    np.testing.assert_array_equal(theta, load_file(str(shipped))["theta"])


def test_a_shipped_start_is_announced(capsys):
    tc = train_config_from_args(build_parser().parse_args(["train", "--env", "udssc"]))
    _say_start(tc)
    err = capsys.readouterr().err
    assert "udssc-v2-raster-fs-clone.safetensors" in err and "--init-policy none" in err
    _say_start(train_config_from_args(build_parser().parse_args(["train", "--env", "circle"])))
    assert capsys.readouterr().err == ""
