"""Why the old headline policy jams seed 12 (its speed map: seed12-speedmap.png): one episode of
a policy and of IDM on the same seed, each agent's speed, gap, leader speed, road and the
correction it chose every decision, and where the vehicles stand still.

    python baselines/es/udssc-v2-headline/diagnose_jam.py [--seed 12] [--policy P] [--out F]

Writes a JSON (per agent and decision: t [s], road, v [m/s], gap [m], v_lead [m/s], a₊
[m/s²]; per 10 s: how many vehicles are stopped, on which roads) and prints the agents that
stopped with a free road ahead (gap > 20 m, below 0.5 m/s): a stop of the policy's own making,
not a queue.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np

import udssc_bench
from udssc_bench.evaluation.policies import load_policy

HERE = Path(__file__).parent


def play(seed: int, policy_file: str | None, alpha: float) -> dict:
    env = udssc_bench.make("udssc-v2", n_agents=4, alpha=alpha)
    act = None
    if policy_file:
        net, _ = load_policy(policy_file)
        act = net.act
    obs, _ = env.reset(seed=seed, options={"alpha": alpha})
    view = env.view
    agents: dict[str, list] = {a: [] for a in env.agents}
    stopped: list[dict] = []
    t = 0
    ret = 0.0
    while env.agents:
        actions = act(obs) if act else {a: np.zeros(1, np.float32) for a in obs}
        rows = view.agent_rows
        v, v_lead, gap = view.follow(rows)
        roads = view.sim.road_ids([view.ids[r] for r in rows])
        for k, a in enumerate(view.agents):
            agents[a].append(
                [t, roads[k], float(v[k]), float(min(gap[k], 999.0)), float(v_lead[k]),
                 float(actions[a][0])]
            )  # fmt: skip
        obs, rew, term, trunc, _ = env.step(actions)
        ret += float(np.mean(list(rew.values()))) if rew else 0.0
        t += 1
        if t % 10 == 0:
            speeds = view.speeds
            still = [i for i, s in enumerate(speeds) if s < 0.5]
            where = Counter(view.sim.road_ids([view.ids[i] for i in still]))
            stopped.append({"t": t, "stopped": len(still), "roads": dict(where.most_common(4))})
    env.close()
    return {"return": ret, "agents": agents, "stopped": stopped}


def own_stops(run: dict) -> list[tuple[str, int, str, float, float]]:
    """(agent, t, road, gap, a₊) where an agent stood (< 0.5 m/s) with more than 20 m free."""
    out = []
    for a, rows in run["agents"].items():
        for t, road, v, gap, _, ap in rows:
            if v < 0.5 and gap > 20.0:
                out.append((a, t, road, gap, ap))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--policy", default=str(HERE / "policy.safetensors"))
    ap.add_argument("--out", default=str(HERE / "jam-seed12.json"))
    args = ap.parse_args()
    runs = {"policy": play(args.seed, args.policy, 0.3), "idm": play(args.seed, None, 0.0)}
    Path(args.out).write_text(json.dumps({"seed": args.seed, "policy": args.policy, **runs}) + "\n")
    for name, run in runs.items():
        print(f"{name}: return {run['return']:.1f}")
        peak = max(run["stopped"], key=lambda s: s["stopped"])
        print(f"  most vehicles stopped: {peak['stopped']} at {peak['t']} s, on {peak['roads']}")
        stops = own_stops(run)
        per = Counter((a, road) for a, _, road, _, _ in stops)
        print(f"  agent-seconds stopped with > 20 m free: {len(stops)} {dict(per.most_common(5))}")


if __name__ == "__main__":
    main()
