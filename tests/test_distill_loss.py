"""The DAgger script's loss (``baselines/imitation/distill.py``): plain MSE at weight 1, a
cautious student above it. Pure logic: no SUMO is started."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest
import torch

SCRIPT = Path(__file__).resolve().parent.parent / "baselines" / "imitation" / "distill.py"


@pytest.fixture(scope="module")
def distill():
    spec = importlib.util.spec_from_file_location("distill", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_weight_one_is_the_plain_mean_squared_error(distill):
    g = torch.Generator().manual_seed(0)
    pred, target = torch.randn(257, 1, generator=g), torch.randn(257, 1, generator=g)
    assert torch.equal(
        distill.weighted_sq_error(pred, target, 1.0), torch.mean((pred - target) ** 2)
    )


def test_errors_above_the_teacher_carry_the_weight(distill):
    pred = torch.tensor([[2.0], [-1.0], [0.0]])
    target = torch.zeros(3, 1)
    # (3·2² + 1·1² + 0) / 3: the over-acceleration counts three times, the under once
    # (the other way round it would be 7/3)
    assert distill.weighted_sq_error(pred, target, 3.0).item() == pytest.approx(13.0 / 3.0)


def test_the_minimiser_sits_below_the_teachers_mean(distill):
    # labels −1 and +1 (mean 0); with weight 3 the loss 3(c+1)² + (c−1)² is least at c = −½
    target = torch.tensor([[-1.0], [1.0]])
    c = torch.zeros(1, requires_grad=True)
    opt = torch.optim.SGD([c], lr=0.1)
    for _ in range(300):
        opt.zero_grad()
        distill.weighted_sq_error(c.expand(2, 1), target, 3.0).backward()
        opt.step()
    assert c.item() == pytest.approx(-0.5, abs=1e-4)


def test_an_unknown_randomize_preset_is_refused_before_any_episode(tmp_path):
    proc = subprocess.run(
        [sys.executable, str(SCRIPT), "--teacher", "t.safetensors", "--out", str(tmp_path)]
        + ["--randomize", "weather"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert "invalid choice: 'weather'" in proc.stderr and "sensor" in proc.stderr
    assert not any(tmp_path.iterdir())  # nothing written
