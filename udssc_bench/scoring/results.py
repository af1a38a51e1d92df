"""Results files: where they are written, and how a file that arrives from outside is read.

A results file is named after its entry (``<folder>/<name>.json``) and is written only inside
its folder, atomically, and never over another entry unless the operator says ``replace``. When
``leaderboard build`` or ``compare`` reads one, it is untrusted input (it can come in a pull
request): its schema is checked, its name must be a slug equal to the file's stem, and a broken
file is named in a one-line :class:`ResultsError`.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from udssc_bench.atomic import atomic_write_text
from udssc_bench.scoring.fields import (
    FieldError,
    check_keys,
    check_metadata,
    check_name,
    check_number,
    check_text,
)

MAX_RESULTS_BYTES = 4 * 1024 * 1024
STATUSES = ("ok", "disqualified", "failed")
_OK_NUMBERS = ("alpha", "mean_return", "idm_mean_return", "mean_speed_mps", "mean_v_std_mps")


class ResultsError(ValueError):
    """A results file is missing, unreadable or breaks the schema; the message names the file."""


def results_path(folder: Path, name: str) -> Path:
    """``folder/<name>.json`` for a checked ``name``, proven to stay inside ``folder``."""
    check_name(name, allow_reserved=True)
    root = folder.resolve()
    path = (root / f"{name}.json").resolve()
    if path.parent != root:
        raise FieldError(f"name {name!r} would write outside {folder}")
    return path


def claim(folder: Path, name: str, replace: bool = False) -> Path:
    """The results path of ``name``, refused when it already holds an entry and not ``replace``
    (checked before scoring, so no scoring time is lost)."""
    path = results_path(folder, name)
    if path.exists() and not replace:
        raise FieldError(
            f"an entry named {name!r} already exists ({path}): choose another name, or pass "
            "--replace to score it again"
        )
    return path


def write_result(result: dict[str, Any], folder: Path, replace: bool = False) -> Path:
    """Write ``result`` as ``folder/<submission name>.json`` (atomic; see :func:`claim`)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = claim(folder, result["submission"]["name"], replace)
    atomic_write_text(path, json.dumps(result, indent=2, sort_keys=True) + "\n")
    return path


def _check_track(tid: str, t: Any, is_twin: bool = False, current: bool = False) -> None:
    where = f"tracks.{tid}"
    if not isinstance(t, dict):
        raise FieldError(f"{where} must be a table")
    if t.get("status") not in STATUSES:
        raise FieldError(f"{where}.status must be one of {', '.join(STATUSES)}")
    if t["status"] != "ok":
        check_text(t.get("reason"), f"{where}.reason", 2000)
        return
    for key in _OK_NUMBERS:
        check_number(t.get(key), f"{where}.{key}")
    for key in ("returns", "idm_returns", "ci95", "seeds"):
        values = t.get(key)
        if not isinstance(values, list) or not values:
            raise FieldError(f"{where}.{key} must be a non-empty list of numbers")
        for i, v in enumerate(values):
            check_number(v, f"{where}.{key}[{i}]")
    if len(t["returns"]) != len(t["seeds"]) or len(t["idm_returns"]) != len(t["seeds"]):
        raise FieldError(f"{where}: returns, idm_returns and seeds differ in length")
    if len(t["ci95"]) != 2:
        raise FieldError(f"{where}.ci95 must hold two numbers")
    c = t.get("collisions")
    if isinstance(c, bool) or not isinstance(c, int) or c < 0:
        raise FieldError(f"{where}.collisions must be a count")
    twin = t.get("twin")
    if twin is not None:
        if is_twin:
            raise FieldError(f"{where}.twin: a twin has no twin")
        _check_track(f"{tid}.twin", twin, is_twin=True)
        if twin["status"] == "ok":
            if twin["seeds"] != t["seeds"]:
                raise FieldError(f"{where}.twin.seeds differ from the track's")
            for key in ("vs_idm", "drop"):
                _check_paired(twin.get(key), f"{where}.twin.{key}")
    _check_efficiency(t.get("efficiency"), where, len(t["seeds"]))
    _check_shield(t, where)
    if current and not is_twin:
        _check_safety(t.get("safety"), where, t)


_SAFETY_NUMBERS = (
    "conflict_agent_s",
    "agent_s",
    "conflict_rate",
    "idm_conflict_rate",
    "limit",
)


def _check_safety(block: Any, where: str, t: dict) -> None:
    """protocol-v5's safety block (:mod:`udssc_bench.scoring.safety`), required of an ok track
    of the current protocol: its seeds, and a part per condition the track played."""
    from udssc_bench.scoring.safety import CONDITIONS

    at = f"{where}.safety"
    if not isinstance(block, dict):
        raise FieldError(f"{at} is missing: protocol-v5 results carry the safety rule's figures")
    check_keys(block, ("seeds", *CONDITIONS), at)
    seeds = block.get("seeds")
    if not isinstance(seeds, dict) or seeds.get("track") != t["seeds"]:
        raise FieldError(f"{at}.seeds.track must be the track's seeds")
    fresh = seeds.get("fresh")
    if not isinstance(fresh, list) or not fresh:
        raise FieldError(f"{at}.seeds.fresh must be a non-empty list of seeds")
    for i, v in enumerate(fresh):
        check_number(v, f"{at}.seeds.fresh[{i}]")
    played = ["nominal"] + (["twin"] if (t.get("twin") or {}).get("status") == "ok" else [])
    for cond in played:
        part = block.get(cond)
        if not isinstance(part, dict):
            raise FieldError(f"{at}.{cond} must be a table")
        for key in _SAFETY_NUMBERS:
            check_number(part.get(key), f"{at}.{cond}.{key}")
        for key in ("episodes", "collisions"):
            c = part.get(key)
            if isinstance(c, bool) or not isinstance(c, int) or c < 0:
                raise FieldError(f"{at}.{cond}.{key} must be a count")
        if part["episodes"] != len(t["seeds"]) + len(fresh):
            raise FieldError(f"{at}.{cond}.episodes must count the track's and the fresh seeds")
        if not isinstance(part.get("holds"), bool):
            raise FieldError(f"{at}.{cond}.holds must be true or false")


def _check_shield(t: dict, where: str) -> None:
    """A shielded track names one of the project's shields and holds its driver's returns."""
    if "shield" not in t:
        if "shield_driver" in t:
            raise FieldError(f"{where}.shield_driver without a shield")
        return
    from udssc_bench.scoring.protocol import PROTOCOL_SHIELDS

    shielded = [s for s in PROTOCOL_SHIELDS if s != "none"]
    if t["shield"] not in shielded:
        raise FieldError(f"{where}.shield must be one of {', '.join(shielded)}")
    d = t.get("shield_driver")
    if not isinstance(d, dict):
        raise FieldError(f"{where}.shield_driver must be a table")
    values = d.get("returns")
    if not isinstance(values, list) or len(values) != len(t["seeds"]):
        raise FieldError(f"{where}.shield_driver.returns must hold one number per seed")
    for i, v in enumerate(values):
        check_number(v, f"{where}.shield_driver.returns[{i}]")
    check_number(d.get("mean_return"), f"{where}.shield_driver.mean_return")
    _check_paired(d.get("vs_driver"), f"{where}.shield_driver.vs_driver")


def _check_paired(p: Any, where: str) -> None:
    """A paired difference: ``{"mean": m, "ci95": [lo, hi]}``."""
    if not isinstance(p, dict):
        raise FieldError(f"{where} must be a table")
    check_number(p.get("mean"), f"{where}.mean")
    ci = p.get("ci95")
    if not isinstance(ci, list) or len(ci) != 2:
        raise FieldError(f"{where}.ci95 must hold two numbers")
    for v in ci:
        check_number(v, f"{where}.ci95")


def _check_efficiency(eff: Any, where: str, n_seeds: int) -> None:
    """The optional efficiency table (:func:`udssc_bench.scoring.score.efficiency`)."""
    if eff is None:
        return
    from udssc_bench.scoring.protocol import EFFICIENCY

    if not isinstance(eff, dict):
        raise FieldError(f"{where}.efficiency must be a table")
    check_keys(eff, EFFICIENCY, f"{where}.efficiency")
    for name, e in eff.items():
        at = f"{where}.efficiency.{name}"
        if not isinstance(e, dict):
            raise FieldError(f"{at} must be a table")
        for side in ("policy", "idm"):
            values = e.get(side)
            if not isinstance(values, list) or len(values) != n_seeds:
                raise FieldError(f"{at}.{side} must hold one number per seed")
            for i, v in enumerate(values):
                check_number(v, f"{at}.{side}[{i}]")
        _check_paired(e.get("vs_idm"), f"{at}.vs_idm")


def check_results(data: Any, stem: str, tracks: tuple[str, ...] | None = None) -> dict:
    """``data`` (a parsed results file named ``<stem>.json``) checked; ``tracks``: the track ids
    it may hold (None: any slug, for archived protocols)."""
    if not isinstance(data, dict):
        raise FieldError("must hold a JSON object")
    check_text(data.get("protocol"), "protocol", 64)
    sub = data.get("submission")
    if not isinstance(sub, dict):
        raise FieldError("submission must be a table")
    check_metadata(sub, allow_reserved=True)
    if sub["name"] != stem:
        raise FieldError(f"submission.name {sub['name']!r} differs from the file's name {stem!r}")
    check_text(sub.get("folder"), "submission.folder", 255)
    hashes = sub.get("files_sha256")
    if not isinstance(hashes, dict):
        raise FieldError("submission.files_sha256 must be a table")
    for f, h in hashes.items():
        check_text(f, "submission.files_sha256 key", 255)
        check_text(h, f"submission.files_sha256[{f!r}]", 64)
    runs = data.get("tracks")
    if not isinstance(runs, dict):
        raise FieldError("tracks must be a table")
    for tid, t in runs.items():
        if tracks is not None:
            check_keys({tid: None}, tracks, "tracks")
            _check_carried(tid, t, data)
        else:
            check_name(tid, "track id", allow_reserved=True)
        _check_track(tid, t, current=tracks is not None)
    return data


def _check_carried(tid: str, t: Any, data: dict) -> None:
    """A track kept from an earlier protocol must be one that protocol shares, and the file must
    say where it was scored."""
    from udssc_bench.scoring.protocol import CARRIED

    if not isinstance(t, dict) or "scored_under" not in t:
        return
    if CARRIED.get(tid) != t["scored_under"]:
        raise FieldError(
            f"tracks.{tid}.scored_under = {t['scored_under']!r}: only a track unchanged since an "
            f"earlier protocol keeps its result ({', '.join(CARRIED) or 'none'}); score it anew"
        )
    prov = data.get("carried_provenance")
    if not isinstance(prov, dict) or tid not in prov.get("tracks", []):
        raise FieldError(
            f"tracks.{tid} was kept from {t['scored_under']} without carried_provenance"
        )


def read_results(path: Path, tracks: tuple[str, ...] | None = None) -> dict[str, Any]:
    """One results file, checked (:func:`check_results`), or a one-line :class:`ResultsError`."""
    try:
        if path.is_symlink() or not path.is_file():
            raise FieldError("is not a regular file")
        if path.stat().st_size > MAX_RESULTS_BYTES:
            raise FieldError(f"is larger than {MAX_RESULTS_BYTES // 2**20} MiB")
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise FieldError(f"is not valid JSON ({str(exc).splitlines()[0]})") from None
        return check_results(data, path.stem, tracks)
    except FieldError as exc:
        raise ResultsError(f"results file {path}: {exc}") from None
