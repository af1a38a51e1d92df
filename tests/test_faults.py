"""Faults injected into real `udssc-bench train` processes: Ctrl-C, a torn checkpoint, a killed
worker. Each asserts what the user sees (exit status, messages) and what is left on disk."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from ppo_args import SMALL as SMALL_PPO

TRAIN = [
    "train",
    "--env",
    "circle",
    "--horizon-steps",
    "200",
    "--warmup-steps",
    "0",
    "--es-pairs",
    "2",
    "--workers",
    "2",
    "--eval-episodes",
    "2",
    "--validate-every",
    "2",
    "--no-verdict",
    "--json",
]


def cli(*args, **kw):
    return subprocess.Popen(
        [sys.executable, "-m", "udssc_bench.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        **kw,
    )


def rows(out):
    path = out / "metrics.jsonl"
    return [json.loads(x) for x in path.read_text().splitlines()] if path.exists() else []


def wait_for(cond, timeout=120):
    t = time.time()
    while not cond():
        if time.time() - t > timeout:
            raise TimeoutError
        time.sleep(0.2)


def test_ctrl_c_keeps_the_last_iteration_and_prints_the_resume_command(tmp_path):
    out = tmp_path / "run"
    proc = cli(*TRAIN, "--iterations", "40", "--checkpoint-every", "50", "--out", str(out))
    wait_for(lambda: len(rows(out)) >= 2)
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert "Traceback" not in err and "interrupted" in err
    n = len(rows(out))
    assert (out / "checkpoints" / f"iter_{n:05d}.safetensors").exists()
    assert (out / "learning_curve.png").exists() and (out / "policy.safetensors").exists()
    assert json.loads((out / "policy.json").read_text())["interrupted"] is True
    resume = err.split("To continue: ")[1].strip()
    assert resume.startswith("udssc-bench train") and resume.endswith("--resume")
    assert f"--out {out}" in resume
    args = resume.split()[1:]
    args[args.index("--iterations") + 1] = str(n + 1)  # finish one more iteration
    done = cli(*args)
    _, err2 = done.communicate(timeout=120)
    assert done.returncode == 0, err2
    assert [r["iteration"] for r in rows(out)] == list(range(1, n + 2))


def test_a_torn_checkpoint_falls_back_to_the_last_good_one(tmp_path):
    out = tmp_path / "run"
    first = cli(*TRAIN, "--iterations", "3", "--checkpoint-every", "1", "--out", str(out))
    assert first.wait(timeout=180) == 0
    newest = out / "checkpoints" / "iter_00003.safetensors"
    data = newest.read_bytes()
    newest.write_bytes(data[: len(data) // 2])  # a crash mid-write, as a non-atomic save leaves
    again = cli(
        *TRAIN, "--iterations", "4", "--checkpoint-every", "1", "--out", str(out), "--resume"
    )
    _, err = again.communicate(timeout=180)
    assert again.returncode == 0, err
    assert "iter_00003.safetensors is damaged" in err
    assert "resuming from iter_00002.safetensors" in err and "Traceback" not in err
    assert [r["iteration"] for r in rows(out)] == [1, 2, 3, 4]
    for ckpt in (out / "checkpoints").glob("iter_*.safetensors"):  # now every one is torn
        ckpt.write_bytes(ckpt.read_bytes()[:100])
    last = cli(*TRAIN, "--iterations", "5", "--out", str(out), "--resume")
    _, err = last.communicate(timeout=180)
    assert last.returncode == 2 and "Traceback" not in err
    assert err.strip().count("\n") == 0 and "nothing to resume from" in err and "--out" in err


def test_a_killed_worker_is_replaced_and_counted_in_the_metrics(tmp_path):
    psutil = pytest.importorskip("psutil")
    out = tmp_path / "run"
    proc = cli(*TRAIN, "--iterations", "4", "--checkpoint-every", "10", "--out", str(out))
    wait_for(lambda: len(rows(out)) >= 1)
    workers = [
        c
        for c in psutil.Process(proc.pid).children()
        if "spawn_main" in " ".join(c.cmdline()) and "resource_tracker" not in " ".join(c.cmdline())
    ]
    assert workers
    workers[0].kill()
    _, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert rows(out)[-1]["worker_restarts"] >= 1


PPO = ["train", "--algo", "ppo", *SMALL_PPO, "--no-verdict"]


def test_ctrl_c_in_ppo_keeps_the_last_iteration_and_prints_ppos_resume_command(tmp_path):
    pytest.importorskip("torchrl")
    out = tmp_path / "ppo"
    proc = cli(*PPO, "--iterations", "300", "--checkpoint-every", "100", "--out", str(out))
    wait_for(lambda: len(rows(out)) >= 2)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert "Traceback" not in err and "interrupted: stopped after iteration" in err
    n = len(rows(out))
    assert (out / "checkpoints" / f"iter_{n:05d}.safetensors").exists()
    assert (out / "learning_curve.png").exists() and (out / "policy.safetensors").exists()
    assert json.loads((out / "policy.json").read_text())["interrupted"] is True
    resume = err.split("To continue: ")[1].strip()
    assert "--algo ppo" in resume and resume.endswith("--resume") and f"--out {out}" in resume
    args = resume.split()[1:]
    args[args.index("--iterations") + 1] = str(n + 1)  # finish one more iteration
    done = cli(*args)
    _, err2 = done.communicate(timeout=180)
    assert done.returncode == 0, err2
    assert [r["iteration"] for r in rows(out)] == list(range(1, n + 2))


def test_the_resume_command_names_each_trainers_own_run_folder():
    pytest.importorskip("torchrl")
    from udssc_bench.cli import build_parser, resume_command

    for algo, folder in (("es", "runs/circle-v0-a0.7-s3"), ("ppo", "runs/circle-v0-ppo-a0.7-s3")):
        argv = ["train", "--algo", algo, "--env", "circle", "--seed", "3"]
        cmd = resume_command(build_parser().parse_args(argv), argv)
        assert cmd.endswith(f"--out {folder} --resume"), cmd
