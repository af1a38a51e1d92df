"""Plain ES against constrained ES (``run.sh`` beside this file): both runs' training curves
(population mean return, mean episode cost and, for the constrained run, λ) in one picture, and
their verdicts side by side in ``compare.json``. From the repository root:
``python baselines/safety/train/compare.py``."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
RUNS = {
    "plain ES": HERE / "plain",
    "constrained ES (--cost-limit 0.5)": HERE / "lagrange",
    "plain ES, --shield ttc": HERE / "shield",
    "constrained ES, --shield ttc": HERE / "shield-lagrange",
}


def metrics(run: Path) -> list[dict]:
    return [json.loads(x) for x in (run / "metrics.jsonl").read_text().splitlines()]


def main() -> None:
    fig, axes = plt.subplots(1, 3, figsize=(15, 4), dpi=110)
    summary = {}
    for k, (label, run) in enumerate(RUNS.items()):
        rows = metrics(run)
        it = [r["iteration"] for r in rows]
        style = {"label": label, "color": f"C{k}", "ls": "-" if k % 2 == 0 else "--"}
        axes[0].plot(it, [r["mean_return"] for r in rows], **style)
        axes[1].plot(it, [r["mean_cost"] for r in rows], **style)
        if "lagrange" in rows[0]:
            axes[2].plot(it, [r["lagrange"] for r in rows], **style)
        verdict = json.loads((run / "verdict.json").read_text())
        keys = ("gain", "above_idm", "collisions", "conflict_rate_s_per_agent_h", "holds")
        summary[label] = {c: {k: verdict[c][k] for k in keys} for c in ("nominal", "twin")}
    idm = [r["idm_return"] for r in metrics(next(iter(RUNS.values())))]
    axes[0].plot(range(1, len(idm) + 1), idm, "k:", lw=1, label="IDM, same episodes")
    titles = ("population mean return (randomised faults)", "mean episode cost [s]", "λ")
    for ax, title in zip(axes, titles, strict=True):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("iteration")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("circle-v0, es-seed fine-tuned under --randomize all: plain ES and constrained ES")
    fig.tight_layout()
    fig.savefig(HERE / "compare.png")
    (HERE / "compare.json").write_text(json.dumps(summary, indent=2) + "\n")


if __name__ == "__main__":
    main()
