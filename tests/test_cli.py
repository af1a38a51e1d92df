import json
import subprocess
import sys
from pathlib import Path

import pytest

from udssc_bench.cli import main


def run_cli(*args, env=None):
    import os

    return subprocess.run(
        [sys.executable, "-m", "udssc_bench.cli", *args],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, **(env or {})},
    )


@pytest.mark.parametrize(
    "cmd",
    [
        [],
        *[
            [c]
            for c in (
                "evaluate",
                "train",
                "sweep",
                "ablate",
                "score",
                "compare",
                "leaderboard",
                "export",
                "replay",
                "bench",
                "networks",
                "robustness",
                "plot",
                "headroom",
            )
        ],
    ],
)
def test_help_everywhere(cmd):
    proc = run_cli(*cmd, "--help")
    assert proc.returncode == 0 and "usage: udssc-bench" in proc.stdout
    assert "%%" not in proc.stdout  # argparse formats help=, not description=
    if cmd == ["evaluate"]:
        assert "--alpha" in proc.stdout and "--help-env" in proc.stdout
        every = run_cli(*cmd, "--help-env").stdout
        assert "--speed-limit-mps" in every and "[m/s]" in every  # units in the help


def test_evaluate_json(capsys):
    rc = main(
        [
            "evaluate",
            "--env",
            "circle",
            "--episodes",
            "2",
            "--seed",
            "4",
            "--horizon-steps",
            "200",
            "--warmup-steps",
            "0",
            "--json",
        ]
    )
    assert rc == 0
    res = json.loads(capsys.readouterr().out)
    assert res["env"] == "circle-v0" and res["seeds"] == [4, 5]
    assert len(res["returns"]) == 2 and res["ci95"][0] <= res["mean_return"] <= res["ci95"][1]
    assert res["sumo_version"] == "1.28.0" and res["config"]["horizon_steps"] == 200
    assert {"git_commit", "udssc_bench_version", "numpy_simd"} <= set(res)


@pytest.mark.parametrize(
    "args, message",
    [
        (["evaluate", "--env", "nope"], "unknown env id 'nope'"),
        (["evaluate", "--alpha", "1.5"], "outside [0, 1]"),
        (["evaluate", "--alpha", "0.5"], "needs a policy"),
        (["evaluate", "--env", "cross", "--ring-length-m", "300"], "not apply to cross-v0"),
        (["evaluate", "--n-humans", "300", "--episodes", "1"], "do not fit"),
        (["evaluate", "--episodes", "0"], "--episodes must be"),
        (["evaluate", "--perturb", "weather"], "unknown perturbation preset 'weather'"),
        (["evaluate", "--perturb", "obs_drop_prob=1"], "obs_drop_prob=1.0 must be < 1"),
        (["evaluate", "--env", "cross", "--perturb", "ring_length_m=250"], "not a perturbation"),
        (["train", "--randomize", "scene"], "evaluation only"),
        (["robustness", "--out", "x"], "at least one --policy"),
        (["robustness", "--out", "x", "--policy", "a.safetensors"], "LABEL=PATH"),
    ],
)
def test_bad_input_is_a_clear_error(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_evaluate_perturb_records_the_levels_it_played(capsys):
    base = ["evaluate", "--episodes", "2", "--horizon-steps", "200", "--warmup-steps", "0"]
    assert main([*base, "--json"]) == 0
    nominal = json.loads(capsys.readouterr().out)
    assert main([*base, "--perturb", "humans,act_lag_s=0.8", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["perturb"] == "humans,act_lag_s=0.8"
    assert res["config"]["human_spread"] == 0.2 and res["config"]["act_lag_s"] == 0.8
    assert res["returns"] != nominal["returns"]
    # a flag given one by one wins over the preset's level
    assert main([*base, "--perturb", "humans", "--human-spread", "0.05", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["config"]["human_spread"] == 0.05


def test_bad_flag_exits_2():
    proc = run_cli("evaluate", "--alpha", "abc")
    assert proc.returncode == 2 and "invalid float value" in proc.stderr


def test_bench_reports_ratios(capsys, tmp_path):
    rc = main(
        ["bench", "--env", "circle", "--repeats", "1", "--json", "--out", str(tmp_path / "b.json")]
    )
    assert rc == 0
    (row,) = json.loads(capsys.readouterr().out)
    stored = json.loads((tmp_path / "b.json").read_text())
    assert stored["rows"] == [row] and {"git_commit", "sumo_version", "compiled_kernels"} <= set(
        stored
    )
    assert row["env"] == "circle-v0" and row["vehicles"] == 22
    for key in ("bare_sumo_steps_per_s", "env_sim_steps_per_s", "raster_agent_frames_per_s"):
        assert row[key] > 0
    assert row["env_over_bare_ratio"] == pytest.approx(
        row["bare_sumo_steps_per_s"] / row["env_sim_steps_per_s"]
    )


def test_bench_refuses_zero_repeats(capsys):
    assert main(["bench", "--env", "circle", "--repeats", "0"]) == 2
    assert "--repeats must be ≥ 1" in capsys.readouterr().err


def test_bench_ratio_is_the_median_of_paired_measurements():
    """Bare SUMO and an episode are timed in pairs; the ratio is the median over the pairs."""
    from udssc_bench.bench import bench_scene

    row = bench_scene("circle", repeats=3, bare_steps=300, horizon_steps=300, warmup_steps=0)
    pairs = row["env_over_bare_by_repeat"]
    assert len(pairs) == 3 and all(r > 0 for r in pairs)
    assert row["env_over_bare_ratio"] == sorted(pairs)[1]
    assert row["episode_sim_steps"] == 300


def test_train_cli_then_evaluate_and_replay_the_policy(tmp_path, capsys):
    run = tmp_path / "run"
    small = ["--horizon-steps", "100", "--warmup-steps", "0"]
    rc = main(
        [
            "train",
            "--env",
            "circle",
            "--iterations",
            "1",
            "--es-pairs",
            "1",
            "--workers",
            "1",
            "--eval-episodes",
            "2",
            "--out",
            str(run),
            "--rerun-every",
            "1",
            "--verdict-seeds",
            "2",
            "--json",
            *small,
        ]
    )
    assert rc == 0
    res = json.loads(capsys.readouterr().out)
    assert res["run_dir"] == str(run) and len(res["evaluation"]["policy_returns"]) == 2
    verdict = json.loads((run / "verdict.json").read_text())
    assert verdict["seeds"] == [700_000, 700_001] == res["verdict"]["seeds"]
    for cond in ("nominal", "twin"):  # the twin plays the leaderboard's levels
        row = verdict[cond]
        assert row["idm_mean"] == res["verdict"][cond]["idm_mean"]
        assert row["holds"] == (row["gain"]["ci95"][0] > 0 and row["collisions"][0] == 0)
    assert verdict["twin_levels"]["act_lag_s"] == 0.5 and "git_commit" in verdict
    assert main(["train", "--env", "circle", "--verdict-seeds", "1", *small]) == 2
    assert "--no-verdict" in capsys.readouterr().err
    assert (run / "rerun" / "iter_00001.rrd").stat().st_size > 0
    policy = str(run / "policy.safetensors")
    assert main(["evaluate", "--policy", policy, "--episodes", "2", "--json", *small]) == 0
    ev = json.loads(capsys.readouterr().out)
    assert ev["alpha"] == 0.7 and ev["policy"] == policy  # α read from the policy's metadata
    assert main(["replay", "--policy", policy, "--out", str(tmp_path / "e.rrd"), *small]) == 0
    assert (tmp_path / "e.rrd").exists()
    assert main(["train", "--env", "circle", "--iterations", "1", "--out", str(run), *small]) == 2
    assert "--resume" in capsys.readouterr().err
    assert main(["train", "--env", "udssc-v9", *small]) == 2


def test_policy_flag_errors(capsys):
    assert main(["replay", "--policy", "idm", "--alpha", "0.5"]) == 2
    assert "plain IDM" in capsys.readouterr().err
    assert main(["evaluate", "--policy", "weights.pkl"]) == 2
    assert "pickle-based" in capsys.readouterr().err


def test_ablate_cli_end_to_end_on_a_tiny_budget(tmp_path, capsys):
    out = tmp_path / "abl"
    rc = main(
        [
            "ablate",
            "--test",
            "centered_ranks",
            "--candidates",
            "centered_ranks,l2",
            "--envs",
            "circle",
            "--runs",
            "2",
            "--budget",
            "1",
            "--es-pairs",
            "1",
            "--workers",
            "1",
            "--eval-episodes",
            "2",
            "--horizon-steps",
            "100",
            "--warmup-steps",
            "0",
            "--out",
            str(out),
            "--json",
        ]
    )
    assert rc == 0
    res = json.loads(capsys.readouterr().out)
    assert res["analysis"]["circle-v0"]["randomised"]["n"] == 2
    rows = [json.loads(x) for x in (out / "scores.jsonl").read_text().splitlines()]
    assert all("overrides" in r and r["env"] == "circle-v0" for r in rows)
    assert (out / "report.md").read_text().startswith("# Ablation of centered_ranks")


def _shown_defaults(help_text):
    """{flag: text of its "(default: …)"} from a command's --help (entries unwrapped)."""
    import re

    entries, current = {}, None
    for line in help_text.splitlines():
        m = re.match(r"\s{2}(--[\w-]+)", line)
        if m:
            current = m.group(1)
            entries[current] = line
        elif current and line.startswith(" " * 6):
            entries[current] += " " + line.strip()
        else:
            current = None
    out = {}
    for flag, text in entries.items():
        text = " ".join(text.split())
        if "(default: " in text:
            out[flag] = text.rsplit("(default: ", 1)[1].rsplit(")", 1)[0]
    return out


def _per_scene(shown, env_ids):
    if ": " not in shown:
        return dict.fromkeys(env_ids, shown)
    out = {}
    for group in shown.split("; "):
        ids, value = group.rsplit(": ", 1)
        out.update(dict.fromkeys(ids.split(", "), value))
    return out


@pytest.mark.parametrize("cmd", ["evaluate", "replay", "train", "sweep", "ablate"])
def test_help_shows_the_defaults_each_command_really_uses(cmd, capsys):
    """Every env-config and ES flag's shown default equals the value the command's own config
    path produces when the flag is not given, on every registered scene."""
    from dataclasses import fields

    from udssc_bench.cli import build_parser
    from udssc_bench.cli.common import config_from_args
    from udssc_bench.cli.train import train_config_from_args
    from udssc_bench.es.strategy import ESConfig
    from udssc_bench.registry import ENVS, config_class

    parser = build_parser()
    text = ""
    for flag in ("--help", "--help-env", "--help-es"):
        if flag == "--help-es" and cmd in ("evaluate", "replay"):
            continue
        with pytest.raises(SystemExit):
            parser.parse_args([cmd, flag])
        text += capsys.readouterr().out
    shown = _shown_defaults(text)
    checked = 0
    for env_id in ENVS:
        extra = ["--test", "centered_ranks"] if cmd == "ablate" else []
        args = parser.parse_args([cmd, "--env", env_id, *extra])
        if cmd in ("evaluate", "replay"):
            cfg, es = config_from_args(env_id, args), None
        else:
            tc = train_config_from_args(args)
            cfg, es = config_class(env_id).from_kwargs(**tc.env_config), tc.es
        for name in {f.name for cls in ENVS.values() for f in fields(cls.config_class)}:
            flag = "--" + name.replace("_", "-")
            if flag not in shown:
                assert cmd == "sweep" and name == "alpha"  # --alphas sets α there
                continue
            want = _per_scene(shown[flag], ENVS)[env_id]
            if want == "–":
                assert name not in {f.name for f in fields(cfg)}, (flag, env_id)
            elif want != "derived":
                assert str(getattr(cfg, name)) == want, (cmd, flag, env_id)
                checked += 1
        for f in fields(ESConfig) if es else ():
            assert shown["--es-" + f.name.replace("_", "-")] == str(getattr(es, f.name))
    assert checked > 100


def test_policy_files_carry_their_origin_and_other_scenes_warn(tmp_path, capsys):
    from udssc_bench.evaluation.policy_files import onnx_origin
    from udssc_bench.export import export

    trained = "baselines/es/circle-v0-100it/alpha_0.70/trial_1/policy.safetensors"
    onnx_path = export(Path(trained), tmp_path, "circle")["onnx"]
    origin = onnx_origin(Path(onnx_path))
    assert origin == {
        "env_id": "circle-v0",
        "alpha": 0.7,
        "observation": "raster",
        "obs_shape": (100, 100, 5),
    }
    short = ["--episodes", "1", "--horizon-steps", "50", "--warmup-steps", "0"]
    for policy in (trained, onnx_path):
        assert main(["evaluate", "--env", "cross", "--policy", policy, *short]) == 0
        err = capsys.readouterr().err
        assert (
            "warning: the policy was trained on circle-v0 (α = 0.7); it now runs on cross-v0" in err
        )
        assert main(["evaluate", "--env", "circle", "--policy", policy, *short]) == 0
        assert "warning" not in capsys.readouterr().err  # α from the file, no warning at home
        assert main(["evaluate", "--env", "circle", "--policy", policy, "--obs-frames", "3"]) == 2
        assert "expects observations of shape (100, 100, 5) (raster)" in capsys.readouterr().err
        assert (
            main(["evaluate", "--env", "circle", "--policy", policy, "--observation", "state"]) == 2
        )
        assert "gives (21,) (state)" in capsys.readouterr().err
        assert (
            main(
                [
                    "evaluate",
                    "--env",
                    "circle",
                    "--policy",
                    policy,
                    *short,
                    "--observation",
                    "raster-marked",
                ]
            )
            == 0
        )
        assert "trained on raster observations, the env gives raster-marked" in (
            capsys.readouterr().err
        )


def test_train_help_fits_a_screen_and_the_rest_is_on_request():
    env = {"COLUMNS": "100"}
    short = run_cli("train", "--help", env=env).stdout
    assert len(short.splitlines()) <= 60, len(short.splitlines())
    assert "--idm-T-s" not in short and "--es-sigma" not in short and "--ppo-lr" not in short
    assert all(f in short for f in ("--help-env", "--help-es", "--help-ppo", "--alpha"))
    assert "--idm-T-s" in run_cli("train", "--help-env", env=env).stdout
    assert "--es-sigma" in run_cli("train", "--help-es", env=env).stdout
    assert "--ppo-lr" in run_cli("train", "--help-ppo", env=env).stdout


def test_old_es_spellings_still_work_with_a_warning(capsys):
    from udssc_bench.cli import build_parser

    args = build_parser().parse_args(["train", "--lr", "0.02", "--no-antithetic"])
    assert args.es_lr == 0.02 and args.es_antithetic is False
    err = capsys.readouterr().err
    assert "--lr is deprecated and goes in the next release: use --es-lr" in err
    assert "use --no-es-antithetic" in err
    new = build_parser().parse_args(["train", "--es-lr", "0.02", "--no-es-antithetic"])
    assert (new.es_lr, new.es_antithetic) == (0.02, False)
    assert capsys.readouterr().err == ""


def test_main_to_file_writes_the_json_and_returns_the_status(tmp_path, capsys):
    from udssc_bench.cli import main_to_file

    out = tmp_path / "board.json"
    assert main_to_file(["leaderboard", "build", "--check"], out) == 0
    assert json.loads(out.read_text()) == {"checked": []}
    assert main_to_file(["evaluate", "--env", "nope"], tmp_path / "bad.json") == 2
    assert "unknown env id 'nope'" in capsys.readouterr().err
