"""Scoring protocol-v1: fixed seeds, paired IDM baseline, per-track statistics, results JSON.

Tracks: ``circle-v0``, ``cross-v0`` and ``udssc-v0`` (4 agents, closed city) at their default
configs.
Each entered track plays the submission on the 10 evaluation seeds and IDM (α = 0) on the same
seeds, on the same worker pool as training. Collision rule: a collision ends the episode; its
return (with the −100 penalty, cut short) counts as it is; collisions are counted per track and
an entry with any collision ranks after every collision-free entry of that track. A policy that
emits NaN or wrongly shaped actions, raises, or needs more than 50 ms per decision on average is
disqualified on that track, with the reason. Scoring twice gives identical numbers.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.es.policy import PolicyConfig
from udssc_bench.es.workers import Task, WorkerSpec, make_pool
from udssc_bench.provenance import provenance
from udssc_bench.registry import config_class
from udssc_bench.scoring.protocol import EVAL_SEEDS
from udssc_bench.scoring.stats import bootstrap_ci95, improvement
from udssc_bench.scoring.submission import Submission

PROTOCOL_ID = "protocol-v1"
TRACKS: tuple[str, ...] = ("circle-v0", "cross-v0", "udssc-v0")


def score_track(sub: Submission, env_id: str, workers: int, backend: str = "local",
                ray_address: str | None = None) -> dict[str, Any]:  # fmt: skip
    """Statistics of one track (see the module docstring)."""
    track = sub.tracks[env_id]
    env_cfg = config_class(env_id)().to_dict()  # the protocol plays each env's defaults
    spec = WorkerSpec(env_id, env_cfg, PolicyConfig().to_dict(), policy_file=str(track.policy))
    tasks = [Task("file", s, alpha=track.alpha) for s in EVAL_SEEDS]
    tasks += [Task("idm", s) for s in EVAL_SEEDS]
    with make_pool(spec, min(workers, len(tasks)), backend, ray_address) as pool:
        res = pool.run(tasks)
    n = len(EVAL_SEEDS)
    mine, idm = res[:n], res[n:]
    bad = [r.extra["disqualified"] for r in mine if "disqualified" in r.extra]
    if bad:
        return {"status": "disqualified", "reason": bad[0], "alpha": track.alpha}
    returns = np.array([r.episode_return for r in mine])
    idm_returns = np.array([r.episode_return for r in idm])
    lo, hi = bootstrap_ci95(returns)
    m, mi = float(returns.mean()), float(idm_returns.mean())
    return {
        "status": "ok",
        "alpha": track.alpha,
        "seeds": list(EVAL_SEEDS),
        "returns": returns.tolist(),
        "mean_return": m,
        "ci95": [lo, hi],
        "idm_returns": idm_returns.tolist(),
        "idm_mean_return": mi,
        "improvement_over_idm": improvement(m, mi),
        "mean_speed_mps": float(np.mean([r.mean_speed_mps for r in mine])),
        "mean_v_std_mps": float(np.mean([r.extra["mean_v_std_mps"] for r in mine])),
        "collisions": int(sum(r.collided for r in mine)),
        "ttc_min_s": float(min(r.extra["ttc_min_s"] for r in mine)),
        # timing varies between runs: kept apart from the scored numbers
        "timing": {"ms_per_decision": float(np.mean([r.extra["ms_per_decision"] for r in mine]))},
    }


def score_submission(sub: Submission, workers: int, backend: str = "local",
                     ray_address: str | None = None) -> dict[str, Any]:  # fmt: skip
    """Score every entered track; the result records protocol, versions and file hashes."""
    tracks = {env: score_track(sub, env, workers, backend, ray_address)
              for env in TRACKS if env in sub.tracks}  # fmt: skip
    timing = {env: t.pop("timing") for env, t in tracks.items() if "timing" in t}
    prov = provenance()
    prov.pop("python", None)
    return {"protocol": PROTOCOL_ID, "submission": sub.meta(), "tracks": tracks,
            "timing": timing, **prov}  # fmt: skip


def write_result(result: dict[str, Any], out_dir: Path) -> Path:
    """``<out_dir>/<submission name>.json``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{result['submission']['name']}.json"
    path.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    return path
