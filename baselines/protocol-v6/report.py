"""protocol-v6's tables in baselines/protocol-v6/README.md, from the committed results
(``leaderboard/results/*.json`` and ``leaderboard/references/degenerate.json``; no SUMO): the
three tracks protocol-v6 added. Every other track carries its protocol-v5 result
(``baselines/protocol-v5/``).

    python baselines/protocol-v6/report.py [--check]

``--check`` fails when the README is not what the files give.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from udssc_bench.scoring.leaderboard import load_results
from udssc_bench.scoring.protocol import CARRIED, TRACK_IDS
from udssc_bench.scoring.protocol_report import report

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "baselines" / "protocol-v6" / "README.md"
NEW = tuple(t for t in TRACK_IDS if t not in CARRIED)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="fail if the README is out of date")
    args = ap.parse_args()
    results = load_results(ROOT / "leaderboard" / "results")
    degenerate = ROOT / "leaderboard" / "references" / "degenerate.json"
    report(README, results, degenerate, NEW, "protocol-v5", args.check)


if __name__ == "__main__":
    main()
