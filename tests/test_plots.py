"""Pictures of episodes drawn from real SUMO runs, read back as PNG files."""

from pathlib import Path

import numpy as np
import pytest

from udssc_bench.cli import main
from udssc_bench.evaluation.rollout import zero_policy
from udssc_bench.plots import plot_episode, record_trace

pytest.importorskip("matplotlib")


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


ROOT = Path(__file__).resolve().parent.parent


def test_loop_traces_hold_positions_along_the_road(make_env, tmp_path):
    env = make_env("cross-v0", horizon_steps=600)
    tr = record_trace(env, zero_policy, seed=1, label="idm", alpha=0.0)
    arcs = np.stack(tr.arc_m)
    assert arcs.shape == (60, 14) and tr.augmented.sum() == 1
    assert (arcs >= 0).all() and (arcs < tr.loop_length_m).all()
    assert 395 < tr.loop_length_m < 410 and len(tr.junctions_m) == 2  # two passes per lap
    v = np.stack(tr.speed)
    moved = np.mod(arcs[1:] - arcs[:-1], tr.loop_length_m)
    err = np.abs(moved - 0.5 * (v[1:] + v[:-1]) * 1.0)  # drove ≈ mean speed × 1 s
    assert err.mean() < 0.1 and err.max() < 1.5  # (hard braking bends the trapezoid a little)
    w, h = png_size(plot_episode([tr, tr], tmp_path / "cross.png"))
    assert w > 1000 and h > 400


def test_city_speed_map(make_env, tmp_path):
    env = make_env("udssc-v1", horizon_steps=600)
    tr = record_trace(env, zero_policy, seed=1, label="idm", alpha=0.0)
    assert len(tr.edge_speed) == 6 and all(tr.edge_speed)
    s, n = next(iter(tr.edge_speed[0].values()))
    assert n > 0 and 0 <= s / n <= 15.0
    png_size(plot_episode([tr], tmp_path / "city.png"))


def test_cli_timespace_and_evaluate_plots(tmp_path, capsys):
    out = tmp_path / "ts.png"
    short = ["--horizon-steps", "300", "--warmup-steps", "0"]
    assert (
        main(
            [
                "plot",
                "timespace",
                "--env",
                "circle",
                "--policy",
                "floor",
                "--compare",
                "idm",
                "--out",
                str(out),
                *short,
            ]
        )
        == 0
    )
    assert png_size(out)[0] > 1000
    assert (
        main(
            [
                "evaluate",
                "--env",
                "circle",
                "--policy",
                "zero",
                "--episodes",
                "1",
                "--plots",
                str(tmp_path / "plots"),
                *short,
            ]
        )
        == 0
    )
    assert (tmp_path / "plots" / "circle-v0-zero-seed0.png").exists()
    assert "picture:" in capsys.readouterr().out


def test_plot_takes_the_observation_type_from_the_policy_file(tmp_path, capsys):
    policy = ROOT / "baselines" / "submissions" / "ppo-state" / "circle-state.safetensors"
    out = tmp_path / "state.png"
    argv = [
        "plot",
        "timespace",
        "--env",
        "circle",
        "--policy",
        str(policy),
        "--compare",
        "idm",
        "--out",
        str(out),
        "--horizon-steps",
        "100",
        "--warmup-steps",
        "0",
    ]
    assert main(argv) == 0, capsys.readouterr().err  # a state policy, no --observation given
    assert out.stat().st_size > 10_000


def test_learning_curve_draws_only_the_series_a_trainer_records(tmp_path, monkeypatch):
    import matplotlib.axes

    from udssc_bench.plots import plot_learning_curve

    labels = []
    real_legend = matplotlib.axes.Axes.legend

    def legend(ax, *a, **k):
        labels.extend(ax.get_legend_handles_labels()[1])
        return real_legend(ax, *a, **k)

    monkeypatch.setattr(matplotlib.axes.Axes, "legend", legend)
    ppo = [{"iteration": i, "mean_return": float(i)} for i in range(1, 6)]  # no population, no IDM
    plot_learning_curve(
        ppo,
        tmp_path / "ppo.png",
        "PPO",
        mean_label="batch episodes",
        levels=((2.0, "IDM"), (3.0, "final actor")),
    )
    assert labels == ["batch episodes", "IDM", "final actor"]
    assert png_size(tmp_path / "ppo.png")[0] > 0
    labels.clear()
    es = [
        {**m, "min_return": 0.0, "max_return": 9.0, "idm_return": 1.0, "theta_returns": [4.0]}
        for m in ppo
    ]
    plot_learning_curve(es, tmp_path / "es.png", "ES")
    assert labels == [
        "population min–max",
        "population mean",
        "IDM (α = 0), same seed",
        "θ episodes",
    ]


def test_a_collision_is_marked_where_and_when_it_ended_the_episode(make_env, tmp_path):
    full = np.full(1, 3.0, dtype=np.float32)
    env = make_env("circle-v0", alpha=1.0, observation="state", horizon_steps=600)
    tr = record_trace(env, lambda obs: dict.fromkeys(obs, full), seed=0, label="floor")
    t, arc = tr.collision
    assert t == tr.t_s[-1] < 60.0 and 0.0 <= arc < tr.loop_length_m
    k = int(np.flatnonzero(tr.augmented)[0])  # the floored agent ran into its leader
    assert arc == pytest.approx(tr.arc_m[-1][k])
    assert tr.label.endswith(f"collision at {t:.1f} s")
    env.close()
    safe = make_env("circle-v0", alpha=1.0, observation="state", horizon_steps=600, shield="ttc")
    tr2 = record_trace(safe, lambda obs: dict.fromkeys(obs, full), seed=0, label="floor")
    assert tr2.collision is None and tr2.t_s[-1] == 60.0
    w, _ = png_size(plot_episode([tr2, tr], tmp_path / "crash.png"))
    assert w > 1000


def test_cli_scene_draws_the_agents_in_red(tmp_path, capsys):
    import cv2

    out = tmp_path / "scene.png"
    assert main(["plot", "scene", "--env", "cross", "--steps", "5", "--out", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    image = cv2.imread(str(out))  # BGR
    red = (image[:, :, 2] > 180) & (image[:, :, 1] < 80) & (image[:, :, 0] < 80)
    white = (image > 200).all(axis=2)
    assert red.any() and white.sum() > red.sum()  # 1 agent among 13 humans


def test_a_reference_is_drawn_at_its_own_decision_interval(tmp_path, monkeypatch):
    # the privileged references decide every 0.1 s; the picture once played them every 1 s
    # (the command's interval), so its return was not the one `evaluate` reports
    import udssc_bench.plots as plots

    seen = []
    real = plots.record_trace

    def spy(env, policy, seed, label, alpha):
        seen.append((label.split(" ")[0], env.config.action_interval_s))
        return real(env, policy, seed, label, alpha)

    monkeypatch.setattr(plots, "record_trace", spy)
    out = tmp_path / "fs.png"
    args = ["--policy", "followerstopper", "--compare", "idm", "--horizon-steps", "200"]
    assert main(["plot", "timespace", "--env", "circle", *args, "--out", str(out)]) == 0
    assert seen == [("followerstopper", 0.1), ("idm", 1.0)]
