"""The README's before/after speed table from a folder written by ``baselines/speed/ab.sh``.

Medians over the rounds, the range of env/bare in brackets. Usage: ``python table.py DIR``.
"""

import json
import statistics
import sys
from pathlib import Path


def main(folder: Path) -> None:
    rows: dict[tuple[str, int, str], list[dict]] = {}
    for side in ("before", "after"):
        for path in sorted(folder.glob(f"{side}-*-*.json")):
            if path.name.endswith("provenance.json"):
                continue
            for row in json.loads(path.read_text()):
                rows.setdefault((row["env"], row["agents"], side), []).append(row)
    order = {"circle-v0": 0, "cross-v0": 1}
    scenes = sorted({(e, a) for e, a, _ in rows}, key=lambda k: (order.get(k[0], 2), k[1]))

    def med(side_rows: list[dict], key: str) -> float:
        return statistics.median(r[key] for r in side_rows)

    def ratio(side_rows: list[dict]) -> str:
        values = [r["env_over_bare_ratio"] for r in side_rows]
        return f"{statistics.median(values):.2f}× ({min(values):.2f}–{max(values):.2f})"

    print(
        "| env | agents | env / bare, before | after | raster agent-frames/s, before | after "
        "| with the pose read, before | after | episode [s], before | after |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for env, agents in scenes:
        b, a = rows[(env, agents, "before")], rows[(env, agents, "after")]
        cells = [ratio(b), ratio(a)]
        for key, fmt in (
            ("raster_agent_frames_per_s", "{:,.0f}"),
            ("frame_with_pose_read_per_s", "{:,.0f}"),
            ("episode_s", "{:.3f}"),
        ):
            cells += [fmt.format(med(b, key)), fmt.format(med(a, key))]
        print(f"| `{env}` | {agents} | " + " | ".join(cells) + " |")
    n = len(next(iter(rows.values())))
    print(f"\n{n} rounds per side.")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
