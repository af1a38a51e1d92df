"""A policy that starts where FollowerStopper is: behaviour cloning of the privileged reference
through the learners' own interface (default: udssc-v2, 4 agents, α = 0.3, a decision every
1 s; ``--env`` and ``--set`` for another scene), as a starting point for ES (``udssc-bench train
--init-policy``).

FollowerStopper needs only the ego speed, the gap and the leader's speed: entries 0–2 of the
state vector, and what five frames of the raster show. Through the learners' interface it beats
IDM by +3.4 % at U = 6 m/s (``baselines/headroom/interface/fs.json``); ES and PPO from a fresh
network found none of it (README, *udssc-v2*). The teacher plays training seeds
(``TRAIN_SEED_BASE`` + k, never the evaluation seeds); the trainer's own network
(:func:`udssc_bench.nets.build_policy`: the MLP on the state vector, the seed's CNN on rasters)
is fitted to the teacher's a₊ on the observations the agents received, by mean squared error.

    python baselines/imitation/fs_clone.py --out baselines/imitation/fs-state-u6
    python baselines/imitation/fs_clone.py --observation raster --steps 2000 \
        --out baselines/imitation/fs-raster-u6
    python baselines/imitation/fs_clone.py --env cross --set n_humans=7 --set n_agents=7 \
        --set reward=flow --alpha 0.7 --u-mps 6.5 --out baselines/scenes/figure-eight/fs-clone-u6.5
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

import udssc_bench
from udssc_bench.config import ConfigError, parse_overrides
from udssc_bench.es.config import TRAIN_SEED_BASE
from udssc_bench.nets import build_policy, initial_parameters, policy_config_for
from udssc_bench.provenance import provenance
from udssc_bench.references import ReferenceController
from udssc_bench.registry import resolve
from udssc_bench.runs import write_policy_file


def collect(env_id: str, config: dict, alpha: float, u_mps: float, episodes: int):
    """(observations (M, *obs_shape), the teacher's a₊ (M,) [m/s²]) over ``episodes`` training
    episodes of ``env_id`` (with ``config``) played by the teacher."""
    env = udssc_bench.make(env_id, alpha=alpha, **config)
    teacher = ReferenceController(env, "followerstopper", u_mps)
    lo, hi = env.config.accel_min_mps2, env.config.accel_max_mps2
    xs, ys = [], []
    try:
        for k in range(episodes):
            obs, _ = env.reset(seed=TRAIN_SEED_BASE + 900_000 + k, options={"alpha": alpha})
            while env.agents:
                act = teacher(obs)
                for a in env.agents:
                    xs.append(obs[a])
                    ys.append(float(np.clip(act[a][0], lo, hi)))
                obs, *_ = env.step(act)
    finally:
        env.close()
    return np.stack(xs), np.asarray(ys, np.float32), env.config


def fit(cfg, x: np.ndarray, y: np.ndarray, steps: int, batch: int, seed: int) -> np.ndarray:
    """The network fitted to (x, y) by Adam on the mean squared error; θ (d,) float32."""
    torch.manual_seed(seed)
    net = build_policy(cfg)
    net.set_flat(initial_parameters(cfg, seed))
    if cfg.kind == "mlp":  # its last layer starts at 1 % scale (a near-zero correction)
        with torch.no_grad():
            net.net[-1].weight.mul_(100.0)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    xt, yt = torch.from_numpy(x), torch.from_numpy(y)
    rng = np.random.default_rng(seed)
    for step in range(steps):
        idx = torch.from_numpy(rng.integers(0, len(x), batch))
        loss = torch.mean((net(xt[idx]) - yt[idx]) ** 2)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 1000 == 0 or step == steps - 1:
            with torch.no_grad():
                full = float(
                    sum(
                        torch.sum((net(xt[i : i + 1024]) - yt[i : i + 1024]) ** 2)
                        for i in range(0, len(x), 1024)
                    )
                    / len(x)
                )
            print(f"step {step}: mse {full:.3f} (m/s²)²")
    return net.get_flat()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--env", default="udssc-v2", help="env id or short name (default: udssc-v2)")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an env config field (repeat; the value read as JSON where it parses: n_agents=7)",
    )
    p.add_argument("--observation", default="state", choices=["state", "raster"])
    p.add_argument("--alpha", type=float, default=0.3)
    p.add_argument("--u-mps", type=float, default=6.0)
    p.add_argument("--episodes", type=int, default=8)
    p.add_argument("--n-agents", type=int, default=None, help="(default: the env's; udssc-v2: 4)")
    p.add_argument("--steps", type=int, default=6000)
    p.add_argument("--batch", type=int, default=512)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    torch.set_num_threads(1)
    env_id = resolve(a.env)
    config: dict = {"observation": a.observation}
    if a.n_agents is not None:
        config["n_agents"] = a.n_agents
    try:
        config.update(parse_overrides(a.set))
    except ConfigError as exc:
        p.error(f"--set {exc}")
    x, y, env_cfg = collect(env_id, config, a.alpha, a.u_mps, a.episodes)
    bounds = np.mean((y <= env_cfg.accel_min_mps2) | (y >= env_cfg.accel_max_mps2))
    print(f"{len(x)} decisions; a₊ mean {y.mean():+.2f} m/s², {bounds:.0%} at the bounds")
    cfg = policy_config_for(env_cfg)
    theta = fit(cfg, x, y, a.steps, a.batch, a.seed)
    a.out.mkdir(parents=True, exist_ok=True)
    meta = {
        "env_id": env_id,
        "env_config": env_cfg.to_dict(),
        "policy_config": cfg.to_dict(),
        "imitation": {
            "teacher": "followerstopper",
            "u_mps": a.u_mps,
            "alpha": a.alpha,
            "episodes": a.episodes,
            "decisions": len(x),
            "steps": a.steps,
            "batch": a.batch,
            "seed": a.seed,
        },
        **provenance(),
    }
    write_policy_file(a.out / "policy.safetensors", theta, meta)
    print(f"wrote {a.out / 'policy.safetensors'}")


if __name__ == "__main__":
    main()
