"""Golden trajectories: what the envs do today, to prove that a speed-up changes nothing.

Each case plays one seeded episode with seeded uniform random corrections (α = 0.5, so the blend,
the rasters and every agent's actions all matter) and records its return, a SHA-1 over every
observation of every agent in order, and one over the final speeds. ``tests/test_golden.py``
replays the cases and compares bit for bit; after a change that is *meant* to change behaviour
(a new env version), rewrite the file with ``python tests/golden.py --write`` and say why in the
commit. The file was re-recorded on x86-64 with AVX2 and no AVX-512 (numpy's X86_V3), from d042e55's
code (the AVX-512 recording differed in the last bit of five slow returns here); on another CPU
numpy's sines, BLAS or libm may differ in the last bit, and the file is then re-recorded there
first (before the change). On a CPU where numpy dispatches to AVX-512, ``--write`` records the
fields that differ from that file into DATA_SIMD under numpy's SIMD level instead, and the test
lays that level's over it: numpy's AVX-512 reductions add in another order, and which cases
that reaches differs between levels (on AVX512_SKX five slow returns in their last bit; on
AVX512_ICL, those five as on AVX2 but four twin cases' final speeds, by about 1e-13 m/s, as the
twin's perturbations go through those reductions; the observations never differ). A level not
in the file is recorded there first; with ``NPY_DISABLE_CPU_FEATURES`` naming the AVX-512
levels, numpy on such a CPU replays DATA itself.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np

from udssc_bench.provenance import numpy_simd

DATA = Path(__file__).parent / "data" / "golden_trajectories.json"
DATA_SIMD = Path(__file__).parent / "data" / "golden_trajectories_simd.json"
"""per numpy SIMD level above AVX2 (``udssc_bench.provenance.numpy_simd``: AVX512_SKX,
AVX512_ICL, …), the cases whose recording differs there from DATA's, and only the fields that
differ: ``expected`` lays them over DATA. Each level is recorded on a machine of that level."""


def simd_level() -> str:
    """The widest SIMD level numpy's kernels dispatch to on this CPU (``AVX2`` on DATA's)."""
    return numpy_simd()


def expected(recorded: dict, overrides: dict, k: str, level: str) -> dict:
    """Case ``k``'s recording for a CPU of numpy SIMD ``level``: ``recorded[k]``, with that
    level's fields for it laid over."""
    return {**recorded[k], **overrides.get(level, {}).get(k, {})}


TWIN = {
    "human_spread": 0.2,
    "obs_noise_std": 0.05,
    "obs_drop_prob": 0.1,
    "obs_latency_frames": 1,
    "obs_pose_noise_m": 0.5,
    "act_delay_steps": 1,
    "act_lag_s": 0.5,
    "act_noise_std_mps2": 0.2,
}
"""the closed tracks' robustness twin (``udssc_bench.scoring.protocol.TWINS``), spelled out"""

FAST = [
    ("circle-v0", {}, 0, 1200),
    ("cross-v0", {}, 0, 1200),
    ("udssc-v1", {}, 0, 600),
    ("udssc-v1", {"traffic": "open"}, 0, 600),
    ("circle-v0", {"observation": "state"}, 0, 1200),
    ("udssc-v1", {"n_agents": 16}, 1, 300),
    ("udssc-v2", {}, 0, 600),
    ("udssc-v2", TWIN, 0, 600),
    ("udssc-v2", {"n_agents": 30, "reward_conflict_weight": 20.0, "observation": "state"}, 0, 300),
    ("udssc-v2", {"n_agents": 30, "reward_conflict_weight": 20.0, "observation": "state", **TWIN},
     0, 300),
    ("circle-v0", {"shield": "ttc", **TWIN}, 0, 1200),
    ("cross-v0", {"shield": "gipps"}, 0, 1200),
    ("udssc-v2", {"shield": "ttc", **TWIN}, 0, 300),
    ("cross-v0", {"n_humans": 7, "n_agents": 7, "reward": "flow"}, 0, 1200),
    ("cross-v0", {"n_humans": 0, "n_agents": 14, "reward": "flow"}, 0, 1200),
    ("merge-v0", {}, 0, 1200),
    ("udssc-roundabout-v0", {}, 0, 1200),
    ("bottleneck-v0", {}, 0, 1500),
]  # fmt: skip
"""(env id, config, seed, horizon steps): the fast set (the scored city, 4 agents and the high
share, nominal and on its twin; the shields; Flow's figure eight with 7 and 14 controlled
vehicles as Cross layouts; Flow's on-ramp merge; the UDSSC roundabout merge; Flow's bottleneck)"""

SLOW = [(e, {}, s, 3000) for e in ("circle-v0", "cross-v0", "udssc-v1") for s in range(10)]
"""the raster tracks' protocol seeds 0–9, whole episodes"""


def key(env_id: str, config: dict, seed: int, horizon: int) -> str:
    extra = ",".join(f"{k}={v}" for k, v in sorted(config.items()))
    return f"{env_id}[{extra}] seed={seed} horizon={horizon}"


def record(env_id: str, config: dict, seed: int, horizon: int) -> dict:
    """Return, digests and length of one episode (see the module docstring)."""
    import udssc_bench

    env = udssc_bench.make(env_id, alpha=0.5, horizon_steps=horizon, **config)
    try:
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        h = hashlib.sha1()
        total, steps = 0.0, 0
        while env.agents:
            for a in sorted(obs):
                h.update(a.encode())
                h.update(np.ascontiguousarray(obs[a]).tobytes())
            actions = {a: rng.uniform(-5, 3, 1).astype(np.float32) for a in sorted(env.agents)}
            obs, rewards, *_ = env.step(actions)
            total += rewards[next(iter(rewards))]
            steps += 1
        speeds = np.ascontiguousarray(env.sim.speeds(env.vehicle_ids))
        return {
            "return": total,
            "env_steps": steps,
            "sim_steps": env.sim_steps,
            "obs_sha1": h.hexdigest(),
            "speeds_sha1": hashlib.sha1(speeds.tobytes()).hexdigest(),
        }
    finally:
        env.close()


def main(argv: list[str]) -> None:
    if argv != ["--write"]:
        sys.exit(f"usage: python tests/golden.py --write   (records every case into {DATA})")
    out = {key(*c): record(*c) for c in FAST + SLOW}
    level = simd_level()
    if level in ("AVX2", "baseline"):
        DATA.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
        print(f"wrote {len(out)} cases to {DATA}")
        return
    base = json.loads(DATA.read_text())  # the AVX2 recording stays; only this level's differences
    diff = {k: {f: v for f, v in r.items() if base[k].get(f) != v} for k, r in out.items()}
    overrides = json.loads(DATA_SIMD.read_text()) if DATA_SIMD.exists() else {}
    overrides[level] = {k: d for k, d in diff.items() if d}
    DATA_SIMD.write_text(json.dumps(overrides, indent=1, sort_keys=True) + "\n")
    print(f"wrote the {len(overrides[level])} cases that differ on {level} to {DATA_SIMD}")


if __name__ == "__main__":
    main(sys.argv[1:])
