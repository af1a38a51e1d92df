"""protocol-v5's tables in baselines/protocol-v5/README.md, from its archived results
(``leaderboard/results/protocol-v5/*.json`` and
``leaderboard/references/protocol-v5/degenerate.json``; no SUMO).

    python baselines/protocol-v5/report.py [--check]

``--check`` fails when the README is not what the files give.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from udssc_bench.scoring.leaderboard import load_results
from udssc_bench.scoring.protocol import PROTOCOL_V5_TRACKS
from udssc_bench.scoring.protocol_report import report

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "baselines" / "protocol-v5" / "README.md"
TRACK_IDS = tuple(t.id for t in PROTOCOL_V5_TRACKS)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="fail if the README is out of date")
    args = ap.parse_args()
    results = load_results(ROOT / "leaderboard" / "results" / "protocol-v5", tracks=None)
    degenerate = ROOT / "leaderboard" / "references" / "protocol-v5" / "degenerate.json"
    report(README, results, degenerate, TRACK_IDS, "protocol-v4", args.check)


if __name__ == "__main__":
    main()
