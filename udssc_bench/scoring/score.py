"""Scoring under the current protocol (``udssc_bench.scoring.protocol``): fixed seeds, a paired
IDM baseline, per-track statistics and traffic metrics, a results JSON.

Each entered track plays the submission on the track's evaluation seeds (10 on the loops, 30 in
the city) and IDM (α = 0) on the same seeds, on the same worker pool as training; IDM's episodes
of a track are played once per process and reused by every row scored there (they are the same
bit for bit). Collision rule: a collision that ends an episode
(on the city: one involving an augmented vehicle) counts with its return as it is (−100 penalty,
cut short); an entry with any collision ranks after every collision-free entry of that track. A
policy that emits NaN or wrongly shaped actions, raises, or needs more than 50 ms per decision on
average is disqualified on that track, with the reason. Scoring twice gives identical numbers.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from udssc_bench.evaluation.pool import Task, TaskResult, WorkerError, WorkerSpec, make_pool
from udssc_bench.evaluation.stats import (
    bootstrap_ci95,
    conflict_rate,
    improvement,
    paired_difference,
)
from udssc_bench.nets import PolicyConfig
from udssc_bench.provenance import provenance
from udssc_bench.registry import config_class
from udssc_bench.scoring import protocol
from udssc_bench.scoring.environment import scoring_environment
from udssc_bench.scoring.protocol import (
    CARRIED,
    EFFICIENCY,
    PROTOCOL_ID,
    SHIELD_DRIVER,
    TRACK_IDS,
    TRACKS,
    TWINS,
)
from udssc_bench.scoring.results import write_result
from udssc_bench.scoring.submission import Submission

__all__ = ["PROTOCOL_ID", "TRACK_IDS", "play_track", "score_submission", "write_result"]


_BUILTIN_EPISODES: dict[tuple, list[TaskResult]] = {}
"""(driver, env config, seeds) → the built-in driver's episodes there (IDM, the shield's driver),
as this process played them: every row scored in the process reuses them (bit for bit the same)"""


def track_spec(
    track_id: str, policy_file: str | None = None, twin: bool = False, shield: str = "none"
) -> WorkerSpec:
    """The worker spec of a track: its env at the protocol's config (``twin``: with the
    robustness twin's perturbation levels, :data:`~udssc_bench.scoring.protocol.TWINS`;
    ``shield``: behind the project's shield of that name)."""
    t = TRACKS[track_id]
    levels = TWINS[track_id] if twin else {}
    config = {**t.config, **levels, **({"shield": shield} if shield != "none" else {})}
    env_cfg = config_class(t.env_id).from_kwargs(**config).to_dict()
    return WorkerSpec(t.env_id, env_cfg, PolicyConfig().to_dict(), policy_file=policy_file)


class _Failed(Exception):
    """A worker died twice on one episode: the track fails, with this reason."""


def _run(spec: WorkerSpec, tasks: list[Task], workers: int, backend: str, ray_address) -> list:
    try:
        with make_pool(spec, min(workers, len(tasks)), backend, ray_address) as pool:
            return pool.run(tasks)
    except WorkerError as exc:
        raise _Failed(str(exc).splitlines()[0]) from None


def _builtin_key(name: str, spec: WorkerSpec, seeds: tuple[int, ...]) -> tuple:
    return (name, json.dumps(spec.env_config, sort_keys=True), tuple(seeds))


def _builtin_tasks(name: str, seeds: tuple[int, ...]) -> list[Task]:
    if name == "idm":
        return [Task("idm", s) for s in seeds]
    return [Task("builtin", s, name=name) for s in seeds]


def episodes(
    track_id: str,
    task: Task,
    seeds: tuple[int, ...],
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    policy_file: str | None = None,
    twin: bool = False,
    shield: str = "none",
) -> tuple[list[TaskResult], list[TaskResult], list[TaskResult] | None]:
    """``task`` played on each of ``seeds`` behind ``shield``, unshielded IDM on the same seeds
    and, when shielded, the shield's own driver (:data:`SHIELD_DRIVER`) behind the same shield
    (None otherwise). The built-in drivers come from :data:`_BUILTIN_EPISODES` when this process
    played them already; the rest share the entry's pool where their env is the entry's."""
    spec = track_spec(track_id, policy_file, twin, shield)
    bare = track_spec(track_id, None, twin)
    idm_key = _builtin_key("idm", bare, seeds)
    drv_key = None if shield == "none" else _builtin_key(SHIELD_DRIVER, spec, seeds)
    along = []  # built-in episodes still to play whose env is the entry's
    if shield == "none" and idm_key not in _BUILTIN_EPISODES:
        along.append((idm_key, "idm"))
    if drv_key is not None and drv_key not in _BUILTIN_EPISODES:
        along.append((drv_key, SHIELD_DRIVER))
    tasks = [replace(task, seed=s) for s in seeds]
    for _, name in along:
        tasks += _builtin_tasks(name, seeds)
    res = _run(spec, tasks, workers, backend, ray_address)
    n = len(seeds)
    for k, (key, _) in enumerate(along, 1):
        _BUILTIN_EPISODES[key] = res[k * n : (k + 1) * n]
    if idm_key not in _BUILTIN_EPISODES:  # shielded: IDM plays unshielded, in its own pool
        _BUILTIN_EPISODES[idm_key] = _run(
            bare, _builtin_tasks("idm", seeds), workers, backend, ray_address
        )
    driver = None if drv_key is None else _BUILTIN_EPISODES[drv_key]
    return res[:n], _BUILTIN_EPISODES[idm_key], driver


def play_track(
    track_id: str,
    task: Task,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    policy_file: str | None = None,
    twin: bool = False,
    progress: Callable[[], None] | None = None,
    shield: str = "none",
    fresh: tuple[int, ...] = (),
) -> dict[str, Any]:
    """Play ``task`` (its seed replaced by each of the track's seeds) behind ``shield`` and IDM
    on the same seeds (see :func:`episodes`); the track's statistics (see the module docstring)
    and, when shielded, the shield's driver's returns paired against the entry's.
    ``twin``: on the track's robustness twin. ``fresh``: safety seeds played in the same pool,
    whose totals only are kept (under ``_fresh``, for :func:`with_safety`).
    ``progress``: called once when the track is played."""
    out = _play_track(
        track_id, task, workers, backend, ray_address, policy_file, twin, shield, fresh
    )
    if progress:
        progress()
    return out


def _play_track(
    track_id: str,
    task: Task,
    workers: int,
    backend: str,
    ray_address: str | None,
    policy_file: str | None,
    twin: bool,
    shield: str = "none",
    fresh: tuple[int, ...] = (),
) -> dict[str, Any]:
    seeds = TRACKS[track_id].seeds
    try:
        mine, idm, driver = episodes(
            track_id, task, (*seeds, *fresh), workers, backend, ray_address, policy_file, twin,
            shield,
        )  # fmt: skip
    except _Failed as exc:  # a worker died twice on one episode: fail this track only
        return _not_ok("failed", str(exc), task)
    if (why := _disqualified(mine)) is not None:
        return _not_ok("disqualified", why, task)
    n = len(seeds)
    spare = {"_fresh": _fresh_tallies(mine[n:], idm[n:])} if fresh else {}
    mine, idm, driver = mine[:n], idm[:n], None if driver is None else driver[:n]
    returns = np.array([r.episode_return for r in mine])
    idm_returns = np.array([r.episode_return for r in idm])
    lo, hi = bootstrap_ci95(returns)
    m, mi = float(returns.mean()), float(idm_returns.mean())
    out = {
        "status": "ok",
        "alpha": task.alpha,
        "seeds": list(seeds),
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
        "conflict_rate_s_per_agent_h": conflict_rate([r.extra["metrics"] for r in mine]),
        "idm_conflict_rate_s_per_agent_h": conflict_rate([r.extra["metrics"] for r in idm]),
        "reward_terms": _means(mine, "reward_terms"),
        "metrics": _means(mine, "metrics"),
        "idm_metrics": _means(idm, "metrics"),
        "efficiency": efficiency(mine, idm),
    }
    if shield != "none":
        out["shield"] = shield
        out["shield_driver"] = shield_driver_part(returns, driver)
    if "ms_per_decision" in mine[0].extra:  # timing varies between runs: kept apart
        out["timing"] = {
            "ms_per_decision": float(np.mean([r.extra["ms_per_decision"] for r in mine]))
        }
    return {**out, **spare}


def _disqualified(mine: list[TaskResult]) -> str | None:
    """The first disqualification reason among a policy's episodes, or None."""
    return next((r.extra["disqualified"] for r in mine if "disqualified" in r.extra), None)


def _not_ok(status: str, reason: str, task: Task) -> dict[str, Any]:
    """A track result that is "failed" or "disqualified", with its reason."""
    return {"status": status, "reason": reason, "alpha": task.alpha}


def _fresh_tallies(mine: list[TaskResult], idm: list[TaskResult]) -> tuple:
    """The safety totals of the policy's and IDM's episodes on fresh seeds."""
    from udssc_bench.scoring.safety import tally

    return (
        tally([r.collided for r in mine], [r.extra["metrics"] for r in mine]),
        tally([False] * len(idm), [r.extra["metrics"] for r in idm]),
    )


def shield_driver_part(returns: np.ndarray, driver: list[TaskResult]) -> dict[str, Any]:
    """The shield's own driver on the entry's seeds: its returns, mean, collisions, conflict
    rate and the entry's paired difference to it (entry − driver per seed)."""
    d = [r.episode_return for r in driver]
    return {
        "name": SHIELD_DRIVER,
        "returns": d,
        "mean_return": float(np.mean(d)),
        "collisions": int(sum(r.collided for r in driver)),
        "conflict_rate_s_per_agent_h": conflict_rate([r.extra["metrics"] for r in driver]),
        "vs_driver": paired_difference(returns, d),
    }


def with_twin(
    nominal: dict[str, Any],
    track_id: str,
    task: Task,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    policy_file: str | None = None,
    progress: Callable[[], None] | None = None,
    shield: str = "none",
    fresh: tuple[int, ...] = (),
) -> dict[str, Any]:
    """``nominal`` (a track's result) with its robustness twin played and added as ``twin``:
    the twin's statistics, its levels, its paired difference to IDM and the paired drop from
    nominal (twin − nominal per seed), each a mean with a 95 % bootstrap interval.
    ``progress``: called once, when the twin is played or skipped (``nominal`` not ok)."""
    if nominal.get("status") != "ok":
        if progress:
            progress()
        return nominal
    t = play_track(
        track_id, task, workers, backend, ray_address, policy_file, True, progress, shield, fresh
    )
    t.pop("timing", None)
    t["levels"] = dict(TWINS[track_id])
    if t["status"] == "ok":
        t["vs_idm"] = paired_difference(t["returns"], t["idm_returns"])
        t["drop"] = paired_difference(t["returns"], nominal["returns"])
    return {**nominal, "twin": t}


def with_safety(
    result: dict[str, Any],
    track_id: str,
    task: Task,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    policy_file: str | None = None,
    shield: str = "none",
    progress: Callable[[], None] | None = None,
) -> dict[str, Any]:
    """``result`` (a track's, with its twin) with protocol-v5's safety block
    (:mod:`udssc_bench.scoring.safety`): the task and unshielded IDM played on the fresh
    :data:`~udssc_bench.scoring.protocol.SAFETY_SEEDS`, nominal and twin, pooled with the
    result's own seeds (those a part played along with its own seeds, ``_fresh``, are taken from
    it). A policy disqualified on a fresh seed is disqualified on the track. A result kept from
    an earlier protocol with its safety block (the rule has not changed since protocol-v5) is
    returned as it is. ``progress``: called once, when played or skipped (``result`` not ok or
    kept whole)."""
    from udssc_bench.scoring.safety import rule_part, tally_of_result

    def done(out: dict[str, Any]) -> dict[str, Any]:
        if progress:
            progress()
        return out

    if result.get("status") != "ok" or "safety" in result:  # a kept block stands
        return done(result)
    fresh = tuple(protocol.SAFETY_SEEDS)
    block: dict[str, Any] = {"seeds": {"track": list(result["seeds"]), "fresh": list(fresh)}}
    result = dict(result)
    twin = dict(result["twin"]) if isinstance(result.get("twin"), dict) else None
    if twin is not None:
        result["twin"] = twin
    for cond, part in (("nominal", result), ("twin", twin)):
        if not part or part.get("status") != "ok":
            continue
        played = part.pop("_fresh", None)
        if played is None:  # a kept track: its fresh seeds are played here
            try:
                mine, idm, _ = episodes(
                    track_id, task, fresh, workers, backend, ray_address, policy_file,
                    cond == "twin", shield,
                )  # fmt: skip
            except _Failed as exc:
                return done(_not_ok("failed", str(exc), task))
            if (why := _disqualified(mine)) is not None:
                return done(_not_ok("disqualified", why, task))
            played = _fresh_tallies(mine, idm)
        own, host = played
        block[cond] = rule_part(tally_of_result(part) + own, tally_of_result(part, idm=True) + host)
    return done({**result, "safety": block})


def efficiency(mine: list[TaskResult], idm: list[TaskResult]) -> dict[str, dict]:
    """Each figure of :data:`EFFICIENCY` the episodes recorded: its per-seed values of the
    policy and of IDM (paired by seed) and the paired difference policy − IDM with its 95 %
    bootstrap interval, in the figure's unit."""
    out = {}
    for name in EFFICIENCY:
        p = [r.extra["metrics"].get(name) for r in mine]
        i = [r.extra["metrics"].get(name) for r in idm]
        if any(x is None for x in p + i):
            continue
        out[name] = {"policy": p, "idm": i, "vs_idm": paired_difference(p, i)}
    return out


def _provenance() -> dict[str, Any]:
    """The versions and commit a results file records (every one but Python's)."""
    prov = provenance()
    prov.pop("python", None)
    return prov


def _means(results: list[TaskResult], key: str) -> dict[str, float | None]:
    """Mean over episodes of each entry of ``extra[key]`` (None values skipped)."""
    names = results[0].extra.get(key, {})
    out: dict[str, float | None] = {}
    for name in names:
        vals = [r.extra[key][name] for r in results if r.extra[key].get(name) is not None]
        out[name] = float(np.mean(vals)) if vals else None
    return out


def carried_tracks(old: dict | None, sub: Submission) -> dict[str, dict]:
    """The tracks of an earlier protocol's result ``old`` of ``sub`` that stand under this one
    (:data:`~udssc_bench.scoring.protocol.CARRIED`), each marked ``scored_under``, with its old
    timing: those the submission enters with the same policy file (by its SHA-256) at the same
    α and behind the same shield as ``old`` was scored with. The rest of the folder may have
    changed (tracks added or dropped)."""
    if not old:
        return {}
    old_hashes = old["submission"].get("files_sha256") or {}
    new_hashes = sub.hashes()
    out = {}
    for tid, t in old["tracks"].items():
        entry = sub.tracks.get(tid)
        if CARRIED.get(tid) != old.get("protocol") or entry is None:
            continue
        if t.get("shield", "none") != entry.shield:
            continue
        file = entry.policy.name
        same_file = file in new_hashes and old_hashes.get(file) == new_hashes[file]
        if same_file and t.get("alpha") == entry.alpha:
            timing = old.get("timing", {}).get(tid)
            out[tid] = {
                **t,
                "scored_under": old["protocol"],
                **({"timing": timing} if timing else {}),
            }
    return out


def score_submission(
    sub: Submission,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    old: dict | None = None,
    progress: Callable[[], None] | None = None,
) -> dict[str, Any]:
    """Score every entered track, behind its declared shield; the result records protocol,
    versions and file hashes. ``old``: the submission's result under an earlier protocol, whose
    unchanged tracks are kept instead of played again (:func:`carried_tracks`; their provenance
    is recorded); a kept track plays only its safety seeds (:func:`with_safety`), none when it
    kept its safety block too (the safety rule has not changed since protocol-v5).
    ``progress``: called after each track's nominal, twin and safety part (three times per
    track, the two a kept track skips at once)."""
    kept = carried_tracks(old, sub)
    tracks = {}
    for tid in TRACK_IDS:
        if tid not in sub.tracks:
            continue
        entry = sub.tracks[tid]
        task = Task("file", 0, alpha=entry.alpha)
        policy, shield = str(entry.policy), entry.shield
        if tid in kept:
            if progress:
                progress()
                progress()
            played = kept[tid]
        else:
            fresh = tuple(protocol.SAFETY_SEEDS)
            nominal = play_track(
                tid, task, workers, backend, ray_address, policy, progress=progress,
                shield=shield, fresh=fresh,
            )  # fmt: skip
            played = with_twin(
                nominal, tid, task, workers, backend, ray_address, policy, progress, shield, fresh
            )
        tracks[tid] = with_safety(
            played, tid, task, workers, backend, ray_address, policy, shield, progress
        )
    timing = {tid: t.pop("timing") for tid, t in tracks.items() if "timing" in t}
    prov = _provenance()
    out = {
        "protocol": PROTOCOL_ID,
        "submission": sub.meta(),
        "tracks": tracks,
        "timing": timing,
        "scoring_environment": scoring_environment(),
        **prov,
    }
    if kept:
        out["carried_provenance"] = _carried_provenance(old, sorted(kept), tuple(prov))
    return out


def _carried_provenance(
    old: dict, tracks: list[str], keys: tuple[str, ...] | None = None
) -> dict[str, Any]:
    """Where carried tracks were scored: their protocol and the fields a result records of its
    own provenance (``keys``, default :func:`_provenance`'s), None where the old file predates
    a field."""
    keys = tuple(_provenance()) if keys is None else keys
    return {"protocol": old["protocol"], "tracks": tracks, **{k: old.get(k) for k in keys}}


def add_twins(
    result: dict, sub: Submission, workers: int, backend: str = "local", ray_address=None
) -> dict:
    """An existing result of ``sub`` with the robustness twins of its ok tracks played and
    added (the nominal part is kept as it was scored: the nominal episodes are unchanged by the
    twins' code, as the golden trajectories check). Refused when the submission's files are
    not the ones the result was scored from. The twins' own provenance is recorded."""
    if result.get("protocol") != PROTOCOL_ID:
        raise ValueError(f"the result was scored under {result.get('protocol')}, not {PROTOCOL_ID}")
    if result["submission"].get("files_sha256") != sub.meta().get("files_sha256"):
        raise ValueError(
            f"{sub.name}: the submission's files differ from those its result was scored from; "
            "score it again in full (--replace)"
        )
    tracks = dict(result["tracks"])
    for tid, t in tracks.items():
        if tid in sub.tracks and t.get("status") == "ok":
            task = Task("file", 0, alpha=sub.tracks[tid].alpha)
            tracks[tid] = with_twin(
                t, tid, task, workers, backend, ray_address, str(sub.tracks[tid].policy)
            )
    prov = _provenance()
    return {**result, "tracks": tracks, "twin_provenance": prov}


def degenerate_twins(
    data: dict,
    tracks: tuple[str, ...],
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
) -> dict:
    """The degenerate scores with the robustness twins of ``tracks`` added (as
    :func:`add_twins`)."""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    out = {tid: dict(rows) for tid, rows in data["tracks"].items()}
    for tid in tracks:
        for name, d in DEGENERATE.items():
            task = Task("builtin", 0, alpha=d.alpha, name=name)
            out[tid][name] = with_twin(out[tid][name], tid, task, workers, backend, ray_address)
    prov = _provenance()
    done = set((data.get("twin_provenance") or {}).get("tracks", [])) | set(tracks)
    return {**data, "tracks": out, "twin_provenance": {**prov, "tracks": sorted(done)}}


def degenerate_row(
    tid: str,
    name: str,
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    progress: Callable[[], None] | None = None,
) -> dict:
    """The degenerate policy ``name`` scored on track ``tid`` like an entry, with its twin."""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    task = Task("builtin", 0, alpha=DEGENERATE[name].alpha, name=name)
    nominal = play_track(tid, task, workers, backend, ray_address, progress=progress)
    return with_twin(nominal, tid, task, workers, backend, ray_address, progress=progress)


def degenerate_rows(
    data: dict,
    names: tuple[str, ...],
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    progress: Callable[[], None] | None = None,
) -> dict:
    """The degenerate scores ``data`` with the rows ``names`` played on every track (nominal
    and twin) and put in, the others kept as they were; where each added row was scored is
    recorded in ``rows_provenance``."""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    unknown = [n for n in names if n not in DEGENERATE]
    if unknown:
        raise ValueError(
            f"unknown degenerate policy {unknown[0]!r}; known: {', '.join(DEGENERATE)}"
        )
    out = {tid: dict(rows) for tid, rows in data["tracks"].items()}
    for tid in TRACK_IDS:
        for name in names:
            row = degenerate_row(tid, name, workers, backend, ray_address, progress)
            out.setdefault(tid, {})[name] = row
    prov = _provenance()
    rows = {**(data.get("rows_provenance") or {}), **{n: prov for n in names}}
    return {**data, "tracks": out, "rows_provenance": rows}


def degenerate_kept(old: dict | None) -> list[str]:
    """The tracks whose degenerate rows and twins an earlier protocol's scores ``old`` hold and
    this protocol keeps (:data:`~udssc_bench.scoring.protocol.CARRIED`)."""
    if not old:
        return []
    twinned = set(old.get("twin_provenance", {}).get("tracks", []))
    return [
        t
        for t in TRACK_IDS
        if CARRIED.get(t) == old.get("protocol") and t in twinned & old["tracks"].keys()
    ]


def score_degenerate(
    workers: int,
    backend: str = "local",
    ray_address: str | None = None,
    old: dict | None = None,
    progress: Callable[[], None] | None = None,
) -> dict:
    """Every degenerate policy on every protocol track, scored like an entry (paired IDM).
    ``old``: the scores under an earlier protocol, whose tracks that stand under this one
    (:func:`degenerate_kept`, with their twins) are kept. ``progress``: called after each
    row's nominal and twin part."""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    keep = degenerate_kept(old)
    tracks = {}
    for tid in TRACK_IDS:
        if tid in keep:
            rows = old["tracks"][tid]
            tracks[tid] = {n: {**r, "scored_under": old["protocol"]} for n, r in rows.items()}
            continue
        tracks[tid] = {
            name: degenerate_row(tid, name, workers, backend, ray_address, progress)
            for name in DEGENERATE
        }
    prov = _provenance()
    out = {
        "protocol": PROTOCOL_ID,
        "tracks": tracks,
        "command": "udssc-bench leaderboard degenerate"
        + (" --carry <the earlier protocol's file>" if keep else ""),
        "twin_provenance": {**prov, "tracks": list(TRACK_IDS)},
        **prov,
    }
    if keep:
        out["carried_provenance"] = _carried_provenance(old, keep)
        if old.get("rows_provenance"):  # rows added to the old file later, with their own
            out["rows_provenance"] = old["rows_provenance"]
    return out
