"""Scoring under the current protocol (``udssc_bench.scoring.protocol``): fixed seeds, a paired
IDM baseline, per-track statistics and traffic metrics, a results JSON.

Each entered track plays the submission on the 10 evaluation seeds and IDM (α = 0) on the same
seeds, on the same worker pool as training. Collision rule: a collision that ends an episode
(on the city: one involving an augmented vehicle) counts with its return as it is (−100 penalty,
cut short); an entry with any collision ranks after every collision-free entry of that track. A
policy that emits NaN or wrongly shaped actions, raises, or needs more than 50 ms per decision on
average is disqualified on that track, with the reason. Scoring twice gives identical numbers.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from udssc_bench.evaluation.pool import Task, TaskResult, WorkerError, WorkerSpec, make_pool
from udssc_bench.evaluation.stats import bootstrap_ci95, improvement
from udssc_bench.nets import PolicyConfig
from udssc_bench.provenance import provenance
from udssc_bench.registry import config_class
from udssc_bench.scoring.protocol import EVAL_SEEDS, PROTOCOL_ID, TRACK_IDS, TRACKS
from udssc_bench.scoring.results import write_result
from udssc_bench.scoring.submission import Submission

__all__ = ["PROTOCOL_ID", "TRACK_IDS", "play_track", "score_submission", "write_result"]


def track_spec(track_id: str, policy_file: str | None = None) -> WorkerSpec:
    """The worker spec of a track: its env at the protocol's config."""
    t = TRACKS[track_id]
    env_cfg = config_class(t.env_id).from_kwargs(**t.config).to_dict()
    return WorkerSpec(t.env_id, env_cfg, PolicyConfig().to_dict(), policy_file=policy_file)


def play_track(
    track_id: str,
    task: Task,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    policy_file: str | None = None,
) -> dict[str, Any]:
    """Play ``task`` (its seed replaced by each evaluation seed) and IDM on the protocol's seeds;
    the track's statistics (see the module docstring)."""
    from dataclasses import replace

    tasks = [replace(task, seed=s) for s in EVAL_SEEDS] + [Task("idm", s) for s in EVAL_SEEDS]
    spec = track_spec(track_id, policy_file)
    try:
        with make_pool(spec, min(workers, len(tasks)), backend, ray_address) as pool:
            res = pool.run(tasks)
    except WorkerError as exc:  # a worker died twice on one episode: fail this track only
        return {"status": "failed", "reason": str(exc).splitlines()[0], "alpha": task.alpha}
    n = len(EVAL_SEEDS)
    mine, idm = res[:n], res[n:]
    bad = [r.extra["disqualified"] for r in mine if "disqualified" in r.extra]
    if bad:
        return {"status": "disqualified", "reason": bad[0], "alpha": task.alpha}
    returns = np.array([r.episode_return for r in mine])
    idm_returns = np.array([r.episode_return for r in idm])
    lo, hi = bootstrap_ci95(returns)
    m, mi = float(returns.mean()), float(idm_returns.mean())
    out = {
        "status": "ok",
        "alpha": task.alpha,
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
        "reward_terms": _means(mine, "reward_terms"),
        "metrics": _means(mine, "metrics"),
        "idm_metrics": _means(idm, "metrics"),
    }
    if "ms_per_decision" in mine[0].extra:  # timing varies between runs: kept apart
        out["timing"] = {
            "ms_per_decision": float(np.mean([r.extra["ms_per_decision"] for r in mine]))
        }
    return out


def _means(results: list[TaskResult], key: str) -> dict[str, float | None]:
    """Mean over episodes of each entry of ``extra[key]`` (None values skipped)."""
    names = results[0].extra.get(key, {})
    out: dict[str, float | None] = {}
    for name in names:
        vals = [r.extra[key][name] for r in results if r.extra[key].get(name) is not None]
        out[name] = float(np.mean(vals)) if vals else None
    return out


def score_submission(
    sub: Submission, workers: int, backend: str = "local", ray_address: str | None = None
) -> dict[str, Any]:
    """Score every entered track; the result records protocol, versions and file hashes."""
    tracks = {
        tid: play_track(
            tid,
            Task("file", 0, alpha=sub.tracks[tid].alpha),
            workers,
            backend,
            ray_address,
            policy_file=str(sub.tracks[tid].policy),
        )
        for tid in TRACK_IDS
        if tid in sub.tracks
    }
    timing = {tid: t.pop("timing") for tid, t in tracks.items() if "timing" in t}
    prov = provenance()
    prov.pop("python", None)
    return {
        "protocol": PROTOCOL_ID,
        "submission": sub.meta(),
        "tracks": tracks,
        "timing": timing,
        **prov,
    }


def score_degenerate(workers: int, backend: str = "local", ray_address: str | None = None) -> dict:
    """Every degenerate policy on every protocol track, scored like an entry (paired IDM)."""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    tracks = {
        tid: {
            name: play_track(
                tid, Task("builtin", 0, alpha=d.alpha, name=name), workers, backend, ray_address
            )
            for name, d in DEGENERATE.items()
        }
        for tid in TRACK_IDS
    }
    prov = provenance()
    prov.pop("python", None)
    return {
        "protocol": PROTOCOL_ID,
        "tracks": tracks,
        "command": "udssc-bench leaderboard degenerate",
        **prov,
    }
