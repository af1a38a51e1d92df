"""Result pages written from their result files stay in step with them (no SUMO: the reports
read committed JSON)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(
    "report",
    [
        "baselines/scenes/figure-eight/report.py",
        "baselines/scenes/merge/report.py",
        "baselines/scenes/roundabout/report.py",
        "baselines/scenes/bottleneck/report.py",
        "baselines/protocol-v5/report.py",
        "baselines/protocol-v6/report.py",
        "baselines/reproducibility/report.py",
        "baselines/ppo/report.py",
        "baselines/robustness/report.py",
        "baselines/es/report.py",
    ],
)
def test_the_readme_holds_the_tables_its_files_give(report):
    proc = subprocess.run(
        [sys.executable, report, "--check"], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_a_generated_block_is_rewritten_checked_and_its_markers_required(tmp_path):
    from udssc_bench.markdown_block import update_block

    page = tmp_path / "README.md"
    page.write_text("# Title\n\nprose\n<!-- a -->\nold\n<!-- b -->\nmore prose\n")
    assert not update_block(page, "<!-- a -->", "<!-- b -->", "new\n", check=True)
    assert update_block(page, "<!-- a -->", "<!-- b -->", "new\n")
    assert page.read_text() == "# Title\n\nprose\n<!-- a -->\nnew\n<!-- b -->\nmore prose\n"
    assert update_block(page, "<!-- a -->", "<!-- b -->", "new\n", check=True)
    with pytest.raises(ValueError, match="lacks the markers"):
        update_block(page, "<!-- x -->", "<!-- b -->", "new\n")


def test_the_learned_entries_table_is_read_from_each_runs_verdict(tmp_path):
    import json

    from udssc_bench.scene_report import learned_table

    assert learned_table(tmp_path) == ""  # no run has a verdict yet
    seeds = list(range(700000, 700010))

    def cond(gain, lo, hi, holds, driver=None):
        c = {"gain": {"mean": gain, "ci95": [lo, hi]}, "above_idm": 7, "holds": holds,
             "mean_speed_mps": [6.5, 6.4], "conflict_rate_s_per_agent_h": [0.2, 0.0],
             "collisions": [0, 0]}  # fmt: skip
        return {**c, "vs_shield_driver": driver} if driver else c

    plain = {"seeds": seeds, "nominal": cond(12.0, 3.0, 20.0, True), "twin": cond(-4, -9, 1, False)}
    shielded = {"seeds": seeds, "shield": "ttc",
                "nominal": cond(5.0, 1.0, 9.0, True, {"mean": 2.0, "ci95": [-1.0, 5.0]}),
                "twin": cond(6.0, 2.0, 10.0, True, {"mean": 3.0, "ci95": [0.5, 6.0]})}  # fmt: skip
    for name, v in (("es-state", plain), ("es-state-ttc", shielded)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "verdict.json").write_text(json.dumps(v))
    replayed = {**shielded, "shield": "defensive"}  # the same policy behind another shield
    (tmp_path / "es-state" / "verdict-defensive.json").write_text(json.dumps(replayed))
    (tmp_path / "no-verdict").mkdir()  # a run still going: not listed
    rows = [r for r in learned_table(tmp_path).splitlines() if r.startswith("| `")]
    assert [r.split(" | ")[0:3] for r in rows] == [
        ["| `es-state/`", "none", "nominal"],
        ["| `es-state/`", "none", "twin"],
        ["| `es-state/`", "defensive", "nominal"],
        ["| `es-state/`", "defensive", "twin"],
        ["| `es-state-ttc/`", "ttc", "nominal"],
        ["| `es-state-ttc/`", "ttc", "twin"],
    ]
    assert "+12.0 [+3.0, +20.0]" in rows[0] and rows[0].endswith("| yes | – |")
    assert "-4.0 [-9.0, +1.0]" in rows[1] and "| no |" in rows[1]
    assert rows[3].endswith("| yes | +3.0 [+0.5, +6.0] |")
    assert "6.50 (6.40)" in rows[0] and "0.2 (0.0)" in rows[0] and "0 (0)" in rows[0]
