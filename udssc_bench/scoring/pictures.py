"""The pictures of the leaderboard's entry pages: per-seed returns against IDM (paired), and the
entry's first protocol seed beside IDM (a time–space diagram on the loops, a speed map in the
city). Untrusted ONNX policies play in their sandbox, as when they are scored."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from udssc_bench.scoring.protocol import TRACK_IDS, TRACKS
from udssc_bench.scoring.site import picture_names


def paired_plot(t: dict, name: str, track: str, out: Path) -> Path:
    """Each seed's return of the entry and of IDM, joined by a line (the paired comparison)."""
    from udssc_bench.plots import _plt, _save

    plt = _plt()
    seeds, mine, idm = np.array(t["seeds"]), np.array(t["returns"]), np.array(t["idm_returns"])
    fig, ax = plt.subplots(figsize=(7, 3.4), dpi=100)
    for s, a, b in zip(seeds, mine, idm, strict=True):
        ax.plot([s, s], [b, a], color="#4a8" if a >= b else "#c44", lw=1.5)
    ax.scatter(seeds, idm, color="#777", label=f"IDM (mean {idm.mean():.1f})", zorder=3)
    ax.scatter(seeds, mine, color="#1f77b4", label=f"{name} (mean {mine.mean():.1f})", zorder=3)
    ax.set_xticks(seeds)
    ax.set_xlabel("evaluation seed")
    ax.set_ylabel("episode return")
    ax.set_title(f"{name} on {track}: per seed against IDM", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _save(plt, fig, out)


def episode_picture(result: dict, track: str, out: Path) -> Path | None:
    """The entry's first protocol seed beside IDM (behind the shield the entry declares there;
    IDM, at α = 0, is never shielded); None when its policy cannot be played."""
    from udssc_bench.evaluation.guard import Disqualified, GuardedPolicy
    from udssc_bench.evaluation.policy_files import PolicyFileError
    from udssc_bench.evaluation.rollout import zero_policy
    from udssc_bench.plots import plot_episode, record_trace
    from udssc_bench.registry import make
    from udssc_bench.scoring.submission import load_submission

    name = result["submission"]["name"]
    # a scored result: its name passed the scorer (the project's own rows under --baseline)
    sub = load_submission(result["submission"]["folder"], TRACK_IDS, allow_reserved=True)
    entry = sub.tracks[track]
    spec = TRACKS[track]
    shield = {} if entry.shield == "none" else {"shield": entry.shield}  # as it was scored
    env = make(spec.env_id, **spec.config, **shield)
    closer = None
    try:
        if entry.policy.suffix.lower() == ".onnx":
            from udssc_bench.evaluation.sandbox import SandboxedOnnx

            act = SandboxedOnnx(entry.policy)
            closer = act.close
        else:
            from udssc_bench.evaluation.policies import load_policy

            act = load_policy(entry.policy)[0].act
        seed = TRACKS[track].seeds[0]
        traces = [record_trace(env, GuardedPolicy(act, 1e9), seed, name, entry.alpha)]
        if entry.alpha > 0:
            traces.append(record_trace(env, zero_policy, seed, "IDM", 0.0))
    except (Disqualified, PolicyFileError):
        return None
    finally:
        if closer:
            closer()
        env.close()
    return plot_episode(traces, out)


def draw_pictures(
    results: list[dict], site: Path, tracks: tuple[str, ...] = TRACK_IDS
) -> list[Path]:
    """Every entry's pictures, for the tracks it was scored on among ``tracks`` (default: all
    of the protocol's)."""
    made = []
    for r in results:
        name = r["submission"]["name"]
        for tid, t in r["tracks"].items():
            if t.get("status") != "ok" or tid not in tracks:
                continue
            paired, episode = picture_names(name, tid)
            made.append(paired_plot(t, name, tid, site / paired))
            if (pic := episode_picture(r, tid, site / episode)) is not None:
                made.append(pic)
    return made
