"""``udssc-bench sweep``: the seed's Table I and Figure 5 — ES trained per α, several trials, best
kept, evaluated on fixed seeds against IDM; a table per α and a learning heatmap (iteration × α)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.es.train import TrainConfig, train


def parse_alphas(spec: str) -> list[float]:
    """ "0:1:0.1" (start:stop:step, stop included) or "0,0.5,0.7" → sorted α values in [0, 1]."""
    if ":" in spec:
        parts = [float(x) for x in spec.split(":")]
        if len(parts) != 3 or parts[2] <= 0:
            raise ValueError(f"--alphas {spec!r}: use start:stop:step with step > 0")
        n = int(round((parts[1] - parts[0]) / parts[2]))
        values = [round(parts[0] + k * parts[2], 10) for k in range(n + 1)]
    else:
        values = [float(x) for x in spec.split(",") if x.strip()]
    if not values or any(not 0.0 <= a <= 1.0 for a in values):
        raise ValueError(f"--alphas {spec!r}: every α must lie in [0, 1]")
    return sorted(set(values))


def selection_score(meta: dict[str, Any]) -> float:
    """What picks the best trial: its validation return (seeds disjoint from the evaluation
    seeds, so the reported evaluation is not the one that chose it); runs without validation
    fall back to their evaluation mean."""
    score = meta.get("validation_return")
    return float(meta["evaluation"]["policy_mean"] if score is None else score)


def finished_trial(run: Path, cfg: TrainConfig) -> dict[str, Any] | None:
    """The policy metadata of a trial that already ran to ``cfg.iterations`` and was evaluated
    on ``cfg.eval_episodes`` seeds, else None. Such a trial is kept as it is: its checkpoints
    may be gone (a committed run folder holds none), and training it again would replace it."""
    path = run / "policy.json"
    if not path.exists():
        return None
    meta = json.loads(path.read_text())
    ev = meta.get("evaluation") or {}
    if meta.get("iteration") != cfg.iterations or len(ev.get("seeds", [])) != cfg.eval_episodes:
        return None
    return meta


def sweep(base: TrainConfig, alphas: list[float], trials: int, out: Path) -> dict[str, Any]:
    """Train ``trials`` runs per α (seeds 0…trials−1), keep the best by :func:`selection_score`."""
    rows, curves = [], {}
    for alpha in alphas:
        best = None
        for trial in range(trials):
            run = out / f"alpha_{alpha:.2f}" / f"trial_{trial}"
            cfg = replace(
                base,
                env_config={**base.env_config, "alpha": alpha},
                seed=trial,
                out=str(run),
                resume=run.exists(),
            )
            meta = finished_trial(run, cfg)
            folder = run if meta is not None else train(cfg)
            meta = meta or json.loads((folder / "policy.json").read_text())
            if best is None or selection_score(meta) > best[2]:
                best = (folder, meta["evaluation"], selection_score(meta))
        folder, ev, _ = best
        metrics = [json.loads(x) for x in (folder / "metrics.jsonl").read_text().splitlines()]
        curves[alpha] = [m["mean_return"] for m in metrics]
        rows.append({"alpha": alpha, "best_run": str(folder), **ev})
    result = {"env": base.env, "trials": trials, "iterations": base.iterations, "rows": rows}
    out.mkdir(parents=True, exist_ok=True)
    (out / "sweep.json").write_text(json.dumps(result, indent=2) + "\n")
    (out / "table.md").write_text(format_table(result) + "\n")
    plot_heatmap(curves, out / "heatmap.png", title=f"{base.env}: population mean return")
    return result


def format_table(result: dict[str, Any]) -> str:
    """Markdown: α, mean return of the best trial with its 95 % interval, IDM, improvement."""
    lines = [
        "| α | mean return | 95 % CI | IDM | vs IDM | collisions |",
        "|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        lo, hi = r["policy_ci95"]
        lines.append(
            f"| {r['alpha']:.2f} | {r['policy_mean']:.1f} | [{lo:.1f}, {hi:.1f}] | "
            f"{r['idm_mean']:.1f} | {100 * r['improvement_over_idm']:+.1f}% | "
            f"{r['collisions']} |"
        )
    return "\n".join(lines)


def plot_heatmap(curves: dict[float, list[float]], path: Path, title: str) -> None:
    """Iteration × α heatmap of the population mean return (the seed's Figure 5)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    alphas = sorted(curves)
    n = max(len(c) for c in curves.values())
    grid = np.full((len(alphas), n), np.nan)
    for i, a in enumerate(alphas):
        grid[i, : len(curves[a])] = curves[a]
    fig, ax = plt.subplots(figsize=(7, 0.4 * len(alphas) + 1.5), dpi=110)
    im = ax.imshow(
        grid,
        aspect="auto",
        origin="lower",
        cmap="viridis",
        extent=(0.5, n + 0.5, -0.5, len(alphas) - 0.5),
    )
    ax.set_yticks(range(len(alphas)), [f"{a:.1f}" for a in alphas])
    ax.set_xlabel("iteration")
    ax.set_ylabel("α")
    ax.set_title(title)
    fig.colorbar(im, ax=ax, label="episode return")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
