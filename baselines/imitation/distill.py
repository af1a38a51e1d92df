"""Rasters taught by a state-vector policy: DAgger distillation of a trained state policy (the
teacher, which sees the documented state vector) into the trainer's raster CNN (the student,
which sees only the ego-centric raster), udssc-v2, α = 0.3, a decision every 1 s.

Why: on the 4-agent city, ES on the state vector found a gain with no conflicts (es-city's state
policy, conflict term 0.00), while ES on rasters found a similar gain only with conflicts
(README, *udssc-v2*). If the raster holds what the state vector holds, the student can learn the
teacher's behaviour, conflicts avoided included, by supervised learning.

How (Ross et al. 2011, DAgger): round 0 the teacher drives and the student's rasters are
recorded with the teacher's a₊; in round r ≥ 1 the student drives (the teacher, with
probability ``beta ** r`` per decision) and the teacher labels every raster the student saw. The
CNN is refitted on everything gathered so far, by mean squared error, warm-started from the last
round. The teacher's state vector is drawn from the same simulation at the same instant as the
raster (:class:`udssc_bench.observations.state.StateVector`). Episodes use training seeds
(``TRAIN_SEED_BASE`` + 950 000 + k), never the evaluation seeds.

    python baselines/imitation/distill.py \
        --teacher baselines/es/udssc-v2-state-a0.3-bc-fs-es-w100/policy.safetensors \
        --init baselines/es/udssc-v2-raster-a0.3-bc-fs-es/policy.safetensors \
        --out baselines/imitation/distill-es-city-raster

The high-share layout (30 agents, README *udssc-v2*) takes ``--n-agents 30
--reward-conflict-weight 20`` with its own teacher and ``--episodes 1`` (one episode gives 30
agents' decisions).

``--over-weight K`` weights the squared errors where the student asks for more acceleration than
the teacher by K: a student more cautious than its teacher where the raster leaves the teacher's
action uncertain. ``--randomize all`` plays every episode under faults drawn as ``udssc-bench
train --randomize all`` draws them, while the teacher still labels from the true state. The
dagger-es entry is a chain of four runs: two plain fits, one with ``--over-weight 6``, one with
both flags (``baselines/README.md``, the ``imitation/`` rows).

A step of Adam on 64 rasters costs about 0.25 s on one core of an Intel AVX-512 machine and
0.15–0.2 s on an AMD EPYC one (128 rasters: about 0.37 s); a 4-agent city episode 10–40 s.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

import udssc_bench
from udssc_bench.envs.udssc_v2 import HIGH_SHARE
from udssc_bench.es.config import TRAIN_SEED_BASE
from udssc_bench.evaluation.policies import load_policy
from udssc_bench.nets import build_policy, policy_config_for
from udssc_bench.observations.state import StateVector
from udssc_bench.perturbations.presets import RANDOMIZE, draw
from udssc_bench.perturbations.randomized import levels_stream
from udssc_bench.provenance import provenance
from udssc_bench.runs import init_theta, write_policy_file

SEED_OFFSET = 950_000


def play(
    env,
    teacher,
    student,
    teacher_share: float,
    seed: int,
    rng: np.random.Generator,
    perturb: dict | None = None,
):
    """One training episode: (rasters (M, H, W, C) uint8, teacher's a₊ (M,) float32 [m/s²],
    share of decisions the teacher drove). With ``perturb`` (one episode's levels,
    :mod:`udssc_bench.perturbations`) the student's rasters and everyone's driving meet the
    faults; the teacher's state vector is still read from the simulation's true state."""
    state_obs = StateVector(env.config)
    lo, hi = env.config.accel_min_mps2, env.config.accel_max_mps2
    options: dict = {"alpha": env.config.alpha}
    if perturb:
        options["perturb"] = perturb
    obs, _ = env.reset(seed=seed, options=options)
    xs, ys, by_teacher, n = [], [], 0, 0
    while env.agents:
        view = env.view
        agents = list(view.agents)
        states = state_obs.frames(view, view.agent_rows)
        with torch.inference_mode():
            a_t = teacher(torch.from_numpy(states)).numpy()
        live = [k for k, a in enumerate(agents) if a in obs]
        rasters = np.stack([obs[agents[k]] for k in live])
        if rng.random() < teacher_share:
            a_drive = a_t[live]
            by_teacher += 1
        else:
            with torch.inference_mode():
                a_drive = student(torch.from_numpy(rasters)).numpy()
        n += 1
        xs.append(rasters)
        ys.append(np.clip(a_t[live], lo, hi).astype(np.float32))
        act = {agents[k]: a_drive[j : j + 1].astype(np.float32) for j, k in enumerate(live)}
        obs, *_ = env.step(act)
    return np.concatenate(xs), np.concatenate(ys), by_teacher / max(n, 1)


def weighted_sq_error(pred: torch.Tensor, target: torch.Tensor, over_weight: float) -> torch.Tensor:
    """Mean squared error [(m/s²)²] with the errors where ``pred`` exceeds ``target`` (the
    student asks for more acceleration than the teacher) weighted ``over_weight``; 1 is plain MSE.
    Its minimiser is an expectile below the teacher's mean: a cautious student."""
    err = pred - target
    w = torch.where(err > 0, over_weight, 1.0)
    return torch.mean(w * err**2)


def fit(
    net,
    x: np.ndarray,
    y: np.ndarray,
    steps: int,
    batch: int,
    rng,
    lr: float,
    over_weight: float = 1.0,
) -> float:
    """Adam on :func:`weighted_sq_error`, in place; the final (unweighted) mean squared error on a
    4096-sample subset [(m/s²)²]."""
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    yt = torch.from_numpy(y)
    net.train()
    for _ in range(steps):
        idx = rng.integers(0, len(x), batch)
        loss = weighted_sq_error(net(torch.from_numpy(x[idx])), yt[idx], over_weight)
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()
    sub = rng.choice(len(x), min(4096, len(x)), replace=False)
    with torch.inference_mode():
        pred = torch.cat(
            [net(torch.from_numpy(x[sub[i : i + 512]])) for i in range(0, len(sub), 512)]
        )
    return float(torch.mean((pred - yt[sub]) ** 2))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--teacher", type=Path, required=True, help="state-vector policy .safetensors")
    p.add_argument(
        "--init", type=Path, default=None, help="raster policy to start the student from"
    )
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--alpha", type=float, default=0.3)
    p.add_argument("--n-agents", type=int, default=4)
    p.add_argument(
        "--reward-conflict-weight",
        type=float,
        default=None,
        help=(
            "the env's conflict price (the high-share layout's is "
            f"{HIGH_SHARE['reward_conflict_weight']:g}); the labels do not use it"
        ),
    )
    p.add_argument("--rounds", type=int, default=3, help="DAgger rounds after the teacher's")
    p.add_argument("--episodes", type=int, default=3, help="episodes per round")
    p.add_argument("--beta", type=float, default=0.5, help="teacher share in round r: beta**r")
    p.add_argument("--steps", type=int, default=1000, help="Adam steps per round")
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument(
        "--final-steps", type=int, default=0, help="more Adam steps on all the data at the end"
    )
    p.add_argument(
        "--over-weight",
        type=float,
        default=1.0,
        help=(
            "weight of the squared errors where the student accelerates more than the teacher "
            "(1: plain MSE; above 1: a student more cautious than its teacher)"
        ),
    )
    p.add_argument(
        "--randomize",
        default=None,
        choices=sorted(RANDOMIZE),
        help=(
            "play every episode under a perturbation drawn from this training preset (the "
            "teacher labels from the true state: a student taught to drive through the faults)"
        ),
    )
    p.add_argument(
        "--save-data", type=Path, default=None, help="write the gathered (rasters, a₊) here (.npz)"
    )
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(a.seed)
    rng = np.random.default_rng(a.seed)
    teacher, teacher_meta = load_policy(a.teacher)
    options = {"alpha": a.alpha, "observation": "raster", "n_agents": a.n_agents}
    if a.reward_conflict_weight is not None:
        options["reward_conflict_weight"] = a.reward_conflict_weight
    env = udssc_bench.make("udssc-v2", **options)
    cfg = policy_config_for(env.config)
    student = build_policy(cfg)
    if a.init is not None:
        student.set_flat(init_theta(a.init, cfg))
    student.eval()
    a.out.mkdir(parents=True, exist_ok=True)
    log = (a.out / "fit.log").open("w")

    def say(msg: str) -> None:
        print(msg, flush=True)
        log.write(msg + "\n")
        log.flush()

    draws = levels_stream(a.seed)  # the stream Randomized draws from
    xs: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    rounds = []
    perturbations: list[dict | None] = []
    k = 0
    t0 = time.monotonic()
    try:
        for r in range(a.rounds + 1):
            share = 1.0 if r == 0 else a.beta**r
            shares = []
            for _ in range(a.episodes):
                levels = draw(a.randomize, draws) if a.randomize else None
                x, y, s = play(
                    env, teacher, student, share, TRAIN_SEED_BASE + SEED_OFFSET + k, rng, levels
                )
                k += 1
                perturbations.append(levels)
                xs.append(x)
                ys.append(y)
                shares.append(s)
            x_all, y_all = np.concatenate(xs), np.concatenate(ys)
            with torch.inference_mode():
                before = float(
                    torch.mean((student(torch.from_numpy(xs[-1])) - torch.from_numpy(ys[-1])) ** 2)
                )
            mse = fit(student, x_all, y_all, a.steps, a.batch, rng, a.lr, a.over_weight)
            rounds.append(
                {
                    "round": r,
                    "teacher_share": share,
                    "teacher_drove": float(np.mean(shares)),
                    "decisions": int(len(x_all)),
                    "mse_on_new_before_fit": before,
                    "mse_after_fit": mse,
                    "wall_s": round(time.monotonic() - t0, 1),
                }
            )
            say(json.dumps(rounds[-1]))
        if a.final_steps:
            mse = fit(student, x_all, y_all, a.final_steps, a.batch, rng, a.lr, a.over_weight)
            rounds.append(
                {
                    "final_fit_steps": a.final_steps,
                    "decisions": int(len(x_all)),
                    "mse_after_fit": mse,
                    "wall_s": round(time.monotonic() - t0, 1),
                }
            )
            say(json.dumps(rounds[-1]))
        if a.save_data is not None:
            np.savez(a.save_data, rasters=x_all, a_plus=y_all)
    finally:
        env.close()
    meta = {
        "env_id": "udssc-v2",
        "env_config": env.config.to_dict(),
        "policy_config": cfg.to_dict(),
        "imitation": {
            "method": "dagger",
            "teacher": str(a.teacher),
            "teacher_env_config": teacher_meta.get("env_config", {}),
            "init": None if a.init is None else str(a.init),
            "alpha": a.alpha,
            "n_agents": a.n_agents,
            "episodes_per_round": a.episodes,
            "beta": a.beta,
            "steps_per_round": a.steps,
            "final_steps": a.final_steps,
            "batch": a.batch,
            "lr": a.lr,
            "over_weight": a.over_weight,
            "randomize": a.randomize,
            "perturbations": perturbations,
            "seed": a.seed,
            "train_seeds": [TRAIN_SEED_BASE + SEED_OFFSET, TRAIN_SEED_BASE + SEED_OFFSET + k - 1],
            "rounds": rounds,
        },
        **provenance(),
    }
    write_policy_file(a.out / "policy.safetensors", student.get_flat(), meta)
    say(f"wrote {a.out / 'policy.safetensors'}")


if __name__ == "__main__":
    main()
