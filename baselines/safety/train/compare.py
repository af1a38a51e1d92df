"""Plain against constrained training (``run.sh``: ES, ``run-ppo.sh``: PPO-Lagrangian, beside
this file), each unshielded and behind ttc: the runs' training curves (mean return of the batch's
episodes, mean episode cost and, for the constrained runs, λ) in one picture, a row per trainer,
and their verdicts side by side in ``compare.json``. From the repository root:
``python baselines/safety/train/compare.py``."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
RUNS = {
    "ES (es-seed's Circle policy, 20 iterations)": {
        "plain ES": HERE / "plain",
        "constrained ES (--cost-limit 0.5)": HERE / "lagrange",
        "plain ES, --shield ttc": HERE / "shield",
        "constrained ES, --shield ttc": HERE / "shield-lagrange",
    },
    "PPO (ppo-state's Circle policy, 40 iterations)": {
        "plain PPO": HERE / "ppo-plain",
        "PPO-Lagrangian (--ppo-cost-limit 0.5)": HERE / "ppo-lagrange",
        "plain PPO, --shield ttc": HERE / "ppo-shield",
        "PPO-Lagrangian, --shield ttc": HERE / "ppo-shield-lagrange",
    },
}
KEYS = ("gain", "above_idm", "collisions", "conflict_rate_s_per_agent_h", "holds")


def metrics(run: Path) -> list[dict]:
    return [json.loads(x) for x in (run / "metrics.jsonl").read_text().splitlines()]


def main() -> None:
    fig, axes = plt.subplots(len(RUNS), 3, figsize=(15, 4 * len(RUNS)), dpi=110, squeeze=False)
    summary = {}
    for row, (family, runs) in zip(axes, RUNS.items(), strict=True):
        for k, (label, run) in enumerate(runs.items()):
            rows = metrics(run)
            it = [r["iteration"] for r in rows]
            style = {"label": label, "color": f"C{k}", "ls": "-" if k % 2 == 0 else "--"}
            row[0].plot(it, [r["mean_return"] for r in rows], **style)
            row[1].plot(it, [r["mean_cost"] for r in rows], **style)
            if "lagrange" in rows[0]:
                row[2].plot(it, [r["lagrange"] for r in rows], **style)
            verdict = json.loads((run / "verdict.json").read_text())
            summary[label] = {c: {k: verdict[c][k] for k in KEYS} for c in ("nominal", "twin")}
        first = metrics(next(iter(runs.values())))
        if "idm_return" in first[0]:
            idm = [r["idm_return"] for r in first]
            row[0].plot(range(1, len(idm) + 1), idm, "k:", lw=1, label="IDM, same episodes")
        titles = ("mean return (randomised faults)", "mean episode cost [s]", "λ")
        for ax, title in zip(row, titles, strict=True):
            ax.set_title(f"{family}: {title}", fontsize=9)
            ax.set_xlabel("iteration")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    fig.suptitle("circle-v0 fine-tuned under --randomize all: plain and constrained training")
    fig.tight_layout()
    fig.savefig(HERE / "compare.png")
    (HERE / "compare.json").write_text(json.dumps(summary, indent=2) + "\n")


if __name__ == "__main__":
    main()
