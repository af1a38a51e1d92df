"""The verdict that ``udssc-bench train`` prints at its end, for a policy file of the built-in
network that was not trained in this run (a warm start, an entry): the same held-out seeds,
nominal and twin, paired against IDM and, behind a shield, against the shield's own driver.

    python baselines/es/verdict_of.py POLICY.safetensors --env udssc-v2 --config n_agents=4 \\
        --config alpha=0.3 --config shield=ttc --out verdict.json
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from udssc_bench.config import ConfigError, parse_overrides
from udssc_bench.evaluation.pool import WorkerSpec, make_pool
from udssc_bench.evaluation.verdict import format_verdict, run_verdict
from udssc_bench.nets import policy_config_for
from udssc_bench.provenance import provenance
from udssc_bench.registry import config_class, resolve
from udssc_bench.runs import init_theta


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("policy", help="a .safetensors policy file of the built-in network")
    ap.add_argument("--env", default="udssc-v2")
    ap.add_argument("--config", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--seeds", type=int, default=10, help="held-out seeds (default: 10)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", required=True, help="the verdict JSON to write")
    args = ap.parse_args()
    env_id = resolve(args.env)
    try:
        overrides = parse_overrides(args.config)
    except ConfigError as exc:
        ap.error(f"--config {exc}")
    env_cfg = config_class(env_id).from_kwargs(**overrides)
    pol_cfg = policy_config_for(env_cfg)
    theta = init_theta(Path(args.policy), pol_cfg)
    spec = WorkerSpec(env_id, env_cfg.to_dict(), pol_cfg.to_dict())
    with make_pool(spec, args.workers, "local") as pool:
        verdict = run_verdict(pool, theta, args.seeds, env_cfg)
    print(format_verdict(verdict))
    command = "python baselines/es/verdict_of.py " + " ".join(
        [args.policy, "--env", env_id, *(f"--config {kv}" for kv in args.config), "--out", args.out]
    )
    out = {**verdict, "policy": args.policy, "config": overrides, "command": command}
    Path(args.out).write_text(json.dumps({**out, **provenance()}, indent=2) + "\n")


if __name__ == "__main__":
    main()
