"""The PPO-against-ES table of README.md from the run folders beside this script and ES's
(`baselines/es/obs/`, `baselines/es/udssc-state-s0/`): each cell the run's evaluation on seeds
0–9 (mean return with its 95 % t-interval, the change against IDM's mean on the same seeds),
the city's cells also paired against IDM by seed; the bold PPO cell of a row is the seed that
the validation seeds pick (``validation.json``). ``--check`` fails when the README differs from
what the files give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.stats import mean_ci95
from udssc_bench.markdown_block import report_main

HERE = Path(__file__).resolve().parent
ES = HERE.parent / "es"
BEGIN, END = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"
ROWS = (  # label, ES's evaluation, PPO's run folders (seed 0, seed 1), paired with IDM by seed
    ("Circle, state (21,)", "obs/circle-state/sweep.json", ("circle-state-s0", "circle-state-s1"),
     False),
    ("Circle, raster", "obs/circle-raster/sweep.json", ("circle-raster-s0",), False),
    ("Cross, state (21,)", "obs/cross-state/sweep.json", ("cross-state-s0", "cross-state-s1"),
     False),
    ("Cross, raster", "obs/cross-raster/sweep.json", ("cross-raster-s0",), False),
    ("city (udssc-v1, 4 agents), state (21,)", "udssc-state-s0/result.json",
     ("udssc-state-s0",), True),
)  # fmt: skip


def evaluation(path: Path) -> tuple[dict, int | None]:
    """A run's final evaluation against IDM, and its iterations (None for a sweep's row)."""
    d = json.loads(path.read_text())
    if "rows" in d:  # a sweep: its one α's row
        return d["rows"][0], None
    return d["evaluation"], d["iteration"]


def cell(ev: dict, iterations: int | None, paired: bool, bold: bool = False) -> str:
    """``mean [lo, hi], ±x %`` (``, paired …`` in the city; ``, N collisions in M`` when any)."""
    mean = f"**{ev['policy_mean']:.1f}**" if bold else f"{ev['policy_mean']:.1f}"
    if ev["collisions"]:
        text = f"{ev['policy_mean']:.1f}, {ev['collisions']} collisions in {len(ev['seeds'])}"
    else:
        lo, hi = ev["policy_ci95"]
        text = f"{mean} [{lo:.1f}, {hi:.1f}], {100 * ev['improvement_over_idm']:+.1f} %"
    if paired:
        d = np.asarray(ev["policy_returns"]) - np.asarray(ev["idm_returns"])
        m, lo, hi = mean_ci95(d)
        text += f", paired {m:+.1f} [{lo:+.1f}, {hi:+.1f}]"
    return text + (f" ({iterations} it.)" if iterations is not None else "")


def validation_pick(runs: tuple[str, ...]) -> str | None:
    """The PPO seed whose kept policy returns most on the validation seeds (None without them)."""
    scores = {}
    for run in runs:
        path = HERE / run / "validation.json"
        if path.exists():
            scores[run] = json.loads(path.read_text())["mean_return"]
    return max(scores, key=scores.get) if len(scores) == len(runs) > 1 else None


def table() -> str:
    lines = [
        "| scene, observation | IDM | ES | PPO seed 0 | PPO seed 1 |",
        "|---|---|---|---|---|",
    ]
    for label, es_file, runs, paired in ROWS:
        es, es_it = evaluation(ES / es_file)
        idm = f"{es['idm_mean']:.1f}"
        if paired:
            lo, hi = es["idm_ci95"]
            idm += f" [{lo:.1f}, {hi:.1f}]"
        pick = validation_pick(runs)
        ppo = [cell(*evaluation(HERE / run / "result.json"), paired, run == pick) for run in runs]
        ppo += ["–"] * (2 - len(ppo))
        lines.append(f"| {label} | {idm} | {cell(es, es_it, paired)} | {' | '.join(ppo)} |")
    return "\n".join(lines) + "\n"


def torch_and_onnx() -> str:
    """The city's PPO run as the trainer scored it (torch) beside its ONNX export as the
    leaderboard scored it under protocol-v3, seed 0 and the means."""
    torch_ev, _ = evaluation(HERE / "udssc-state-s0" / "result.json")
    board_file = HERE.parent.parent / "leaderboard/results/protocol-v3/ppo-state.json"
    board = json.loads(board_file.read_text())
    onnx = board["tracks"]["udssc-state-v1"]
    lo, hi = onnx["ci95"]
    pairs = zip(torch_ev["policy_returns"], onnx["returns"], strict=True)
    moved = sum(abs(a - b) > 1e-6 for a, b in pairs)
    return (
        f"The city's PPO run, seed {torch_ev['seeds'][0]}: "
        f"{torch_ev['policy_returns'][0]:.1f} as torch "
        f"(`udssc-state-s0/result.json`), {onnx['returns'][0]:.1f} as ONNX on protocol-v3's board "
        f"(`leaderboard/results/protocol-v3/ppo-state.json`); over seeds 0–9 "
        f"{torch_ev['policy_mean']:.1f} against {onnx['mean_return']:.1f} [{lo:.1f}, {hi:.1f}]; "
        f"{moved} of the {len(onnx['returns'])} seeds differ.\n"
    )


def page() -> str:
    return table() + "\n" + torch_and_onnx()


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, page, __file__))
