"""The seed's Table I from a sweep folder, as the seed ran it: per α, the trials' training
rewards, the best trial by the seed's rule (its training reward: the population's mean return
over the last 5 iterations), and that policy evaluated against IDM on the held-out verdict seeds
(disjoint from training, validation and every protocol's seeds), paired, with a 95 % interval.
The seed's own numbers beside. Writes ``table1.json`` and ``table1.md`` into the sweep folder.

    python baselines/es/table1_report.py baselines/es/table1-circle [--seeds 10] [--workers 2] \\
        [--flow baselines/es/circle-flow]

The heatmap (``heatmap-table1.png``, the seed's Figure 5) is drawn from each α's chosen trial.

Trials still running (fewer iterations than the sweep's) are listed but not chosen.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

SEED_TABLE = {  # the seed paper's Table I (../shared/reference/README.md)
    "circle-v0": [210, 210, 324, 336, 334, 340, 342, 343, 340, 336, 342],
    "cross-v0": [348, 336, 353, 350, 510, 548, 545, 562, 420, 447, 436],
}
LAST = 5
"""iterations whose population mean return makes a trial's training reward"""


def training_reward(run: Path) -> tuple[float, int]:
    """The mean of the population's mean return over the last :data:`LAST` iterations, and the
    number of iterations the run has."""
    rows = [json.loads(x) for x in (run / "metrics.jsonl").read_text().splitlines()]
    return float(np.mean([r["mean_return"] for r in rows[-LAST:]])), len(rows)


def held_out(run: Path, seeds: list[int], workers: int) -> dict:
    """The run's kept policy against IDM on ``seeds``, paired (the trainer's own pool)."""
    from safetensors.numpy import load_file

    from udssc_bench.evaluation.paired import evaluate_theta
    from udssc_bench.evaluation.pool import WorkerSpec, make_pool
    from udssc_bench.evaluation.stats import paired_difference
    from udssc_bench.registry import config_class

    meta = json.loads((run / "policy.json").read_text())
    env_id = meta["train_config"]["env"]
    env_cfg = config_class(env_id).from_kwargs(**meta["env_config"])
    theta = load_file(str(run / "policy.safetensors"))["theta"]
    spec = WorkerSpec(env_id, env_cfg.to_dict(), meta["policy_config"])
    with make_pool(spec, workers, "local") as pool:
        ev = evaluate_theta(pool, theta, seeds)
    ev["vs_idm"] = paired_difference(ev["policy_returns"], ev["idm_returns"])
    return ev


def rows_of(folder: Path, iterations: int, seeds: list[int], workers: int) -> list[dict]:
    """Per α folder of a sweep: its trials' training rewards, the best finished trial by the
    seed's rule, and that policy's held-out evaluation."""
    rows = []
    for alpha_dir in sorted(folder.glob("alpha_*")):
        alpha = float(alpha_dir.name.split("_")[1])
        trials = []
        for run in sorted(alpha_dir.glob("trial_*")):
            if not (run / "metrics.jsonl").exists():
                continue
            reward, n = training_reward(run)
            done = n >= iterations and (run / "policy.json").exists()
            trials.append({"trial": run.name, "training_reward": reward, "iterations": n,
                           "finished": done})  # fmt: skip
        finished = [t for t in trials if t["finished"]]
        row = {"alpha": alpha, "trials": trials}
        if finished:
            best = max(finished, key=lambda t: t["training_reward"])
            row["chosen"] = best["trial"]
            row["held_out"] = held_out(alpha_dir / best["trial"], seeds, workers)
            rewards = [t["training_reward"] for t in finished]
            row["training_reward_mean"] = float(np.mean(rewards))
            row["training_reward_sd"] = float(np.std(rewards, ddof=1)) if len(rewards) > 1 else None
        rows.append(row)
    return rows


def report(folder: Path, n_seeds: int, workers: int, flow: Path | None = None) -> dict:
    from udssc_bench.evaluation.verdict_seeds import VERDICT_SEED_BASE

    seeds = list(range(VERDICT_SEED_BASE, VERDICT_SEED_BASE + n_seeds))
    sweep = (
        json.loads((folder / "sweep.json").read_text()) if (folder / "sweep.json").exists() else {}
    )
    iterations = sweep.get("iterations", 50)
    rows = rows_of(folder, iterations, seeds, workers)
    flow_rows = rows_of(flow, iterations, seeds, workers) if flow is not None else []
    from udssc_bench.provenance import provenance

    env = json.loads(next(folder.glob("alpha_*/trial_*/config.json")).read_text())
    env_id = env["train_config"]["env"]
    return {"env": env_id, "iterations": iterations, "held_out_seeds": seeds, "rows": rows,
            "flow_folder": None if flow is None else flow.as_posix(), "flow_rows": flow_rows,
            "seed_table": SEED_TABLE.get(env_id), **provenance()}  # fmt: skip


def heatmap(folder: Path, rep: dict) -> None:
    """The seed's Figure 5 from the chosen trials: iteration × α, the population mean return."""
    from udssc_bench.es.sweep import plot_heatmap

    curves = {}
    for row in rep["rows"]:
        if "chosen" in row:
            run = folder / f"alpha_{row['alpha']:.2f}" / row["chosen"]
            rows = [json.loads(x) for x in (run / "metrics.jsonl").read_text().splitlines()]
            curves[row["alpha"]] = [r["mean_return"] for r in rows]
    if curves:
        title = f"{rep['env']}: population mean return of each α's chosen trial"
        plot_heatmap(curves, folder / "heatmap-table1.png", title)


def _row(row: dict, s: int | None) -> str:
    done = [t for t in row["trials"] if t["finished"]]
    running = len(row["trials"]) - len(done)
    trials = f"{len(done)}" + (f" (+{running} running)" if running else "")
    if "held_out" not in row:
        return f"| {row['alpha']:.1f} | {trials} | – | – | – | – | – | {s or '–'} |"
    sd = row["training_reward_sd"]
    spread = f"{row['training_reward_mean']:.1f}" + (f" ± {sd:.1f}" if sd is not None else "")
    ho = row["held_out"]
    d = ho["vs_idm"]
    return (
        f"| {row['alpha']:.1f} | {trials} | {spread} | {row['chosen']} | "
        f"{ho['policy_mean']:.1f} | {d['mean']:+.1f} [{d['ci95'][0]:+.1f}, "
        f"{d['ci95'][1]:+.1f}] | {ho['collisions']} | {s or '–'} |"
    )


def markdown(rep: dict) -> str:
    seed = rep["seed_table"] or [None] * len(rep["rows"])
    lines = [
        f"Table I on `{rep['env']}` ({rep['iterations']} iterations per trial): per α the best "
        f"finished trial by its training reward (the population's mean return over its last "
        f"{LAST} iterations, the seed's rule), evaluated with IDM on the held-out seeds "
        f"{rep['held_out_seeds'][0]}–{rep['held_out_seeds'][-1]}, paired.",
        "",
        "| α | trials finished | training reward, mean ± sd | chosen | held-out return | "
        "vs IDM (paired, 95 % CI) | collisions | seed's Table I |",
        "|---|---|---|---|---|---|---|---|",
    ]
    lines += [_row(row, s) for row, s in zip(rep["rows"], seed, strict=False)]
    if rep.get("flow_rows"):
        lines += [
            "",
            f"Under the flow objective (`{rep['flow_folder']}`, the same rule and seeds, scored "
            "on the flow objective; the seed has no such row):",
            "",
            *lines[2:4],
            *[_row(row, None) for row in rep["flow_rows"]],
        ]
    return "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder", type=Path, help="the sweep folder (alpha_*/trial_*)")
    p.add_argument("--seeds", type=int, default=10, help="held-out seeds (default: 10)")
    p.add_argument("--workers", type=int, default=2, help="rollout processes (default: 2)")
    p.add_argument("--flow", type=Path, help="a sweep folder of the flow objective's row")
    args = p.parse_args()
    rep = report(args.folder, args.seeds, args.workers, args.flow)
    heatmap(args.folder, rep)
    (args.folder / "table1.json").write_text(json.dumps(rep, indent=2) + "\n")
    (args.folder / "table1.md").write_text(markdown(rep))
    print(markdown(rep))


if __name__ == "__main__":
    main()
