"""``udssc-bench ablate``: randomised verification of trainer design choices.

The seed paper's warning: adding several changes and seeing an improvement does not show that
each one helps. To test changes C̃ on the base trainer A₀, each run r draws companions Ñ_r from the
other candidates C \\ C̃ at random (each with probability ½, seeded and logged) and trains twice
with the same seed: A₀ ⊕ (C̃ ∪ Ñ_r) and A₀ ⊕ Ñ_r. The effect of C̃ is the mean paired difference,
with a t-interval and an exact sign-flip permutation p-value; the companions are marginalised out
instead of confounding the result. Beside it, the naive before/after comparison A₀ ⊕ C vs A₀
(every candidate on vs none) shows what a one-shot comparison would have credited to C̃.

Candidates are named switches of the trainer (:data:`CANDIDATES`); a change is "on" relative to
the base trainer A₀ (the seed's defaults with the change off).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.evaluation.stats import mean_ci95, sign_flip_p

# name → (what "on" means, config overrides for "off" (A₀), overrides for "on")
CANDIDATES: dict[str, tuple[str, dict[str, Any], dict[str, Any]]] = {
    "antithetic": ("mirrored noise pairs", {"es.antithetic": False}, {"es.antithetic": True}),
    "centered_ranks": (
        "rank fitness shaping",
        {"es.centered_ranks": False},
        {"es.centered_ranks": True},
    ),
    "adam": ("Adam instead of momentum SGD", {"es.optimizer": "sgd"}, {"es.optimizer": "adam"}),
    "l2": ("L2 decay 0.005", {"es.l2": 0.0}, {"es.l2": 0.005}),
    "frames5": ("5 raster frames instead of 1", {"env.obs_frames": 1}, {"env.obs_frames": 5}),
    "alpha07": ("α = 0.7 instead of 1.0", {"env.alpha": 1.0}, {"env.alpha": 0.7}),
}


@dataclass(frozen=True)
class Arm:
    """One training of the study."""

    env: str
    run: int
    seed: int
    changes: tuple[str, ...]

    @property
    def key(self) -> str:
        return f"{self.env}/run{self.run:02d}/" + ("+".join(self.changes) or "base")


Registry = dict[str, tuple[str, dict[str, Any], dict[str, Any]]]


def overrides(changes: Sequence[str], candidates: Sequence[str], registry: Registry) -> dict:
    """Config overrides for a set of "on" changes (every other candidate off)."""
    out: dict[str, Any] = {}
    for name in candidates:
        out.update(registry[name][2] if name in changes else registry[name][1])
    return out


def design(
    test: Sequence[str], candidates: Sequence[str], envs: Sequence[str], runs: int, seed: int
) -> list[tuple[Arm, Arm]]:
    """Paired arms (with C̃, without C̃) per env and run; companions drawn per run."""
    others = [c for c in candidates if c not in test]
    pairs = []
    for env in envs:
        for r in range(runs):
            rng = np.random.default_rng([seed, r])  # same companions on every env for run r
            comp = tuple(c for c in others if rng.random() < 0.5)
            run_seed = seed * 1000 + r
            pairs.append(
                (
                    Arm(env, r, run_seed, tuple(sorted(set(test) | set(comp)))),
                    Arm(env, r, run_seed, comp),
                )
            )
    return pairs


def naive_arms(candidates: Sequence[str], envs: Sequence[str], runs: int, seed: int):
    """Before/after: every candidate on vs none, on the same seeds."""
    every = tuple(sorted(candidates))
    return [
        (Arm(env, r, seed * 1000 + r, every), Arm(env, r, seed * 1000 + r, ()))
        for env in envs
        for r in range(runs)
    ]


def summarise(diffs: np.ndarray) -> dict[str, float]:
    """Mean effect, 95 % t-interval and sign-flip p-value of paired differences."""
    m, lo, hi = mean_ci95(diffs)
    return {"effect": m, "ci95": [lo, hi], "p_value": sign_flip_p(diffs), "n": int(len(diffs))}


def analyse(
    pairs: list[tuple[Arm, Arm]],
    naive: list[tuple[Arm, Arm]],
    scores: dict[str, float],
    candidates: Sequence[str],
    test: Sequence[str],
) -> dict[str, Any]:
    """Per env (and pooled): the randomised effect, the naive one, and the effect conditional on
    each companion being present or absent (interactions show up there)."""
    out: dict[str, Any] = {}
    envs = sorted({a.env for a, _ in pairs})
    for env in [*envs, "all"]:
        sel = [(a, b) for a, b in pairs if env in ("all", a.env)]
        diffs = np.array([scores[a.key] - scores[b.key] for a, b in sel])
        nsel = [(a, b) for a, b in naive if env in ("all", a.env)]
        ndiffs = np.array([scores[a.key] - scores[b.key] for a, b in nsel])
        cond = {}
        for c in candidates:
            if c in test:
                continue
            with_c = [d for d, (_, b) in zip(diffs, sel, strict=True) if c in b.changes]
            without = [d for d, (_, b) in zip(diffs, sel, strict=True) if c not in b.changes]
            cond[c] = {
                "with": float(np.mean(with_c)) if with_c else None,
                "without": float(np.mean(without)) if without else None,
            }
        out[env] = {
            "randomised": summarise(diffs),
            "naive": summarise(ndiffs),
            "conditional_on_companion": cond,
        }
    return out


def run_study(
    test: Sequence[str],
    candidates: Sequence[str],
    envs: Sequence[str],
    runs: int,
    seed: int,
    out: Path,
    score_fn: Callable[[Arm, dict[str, Any]], float],
    progress: bool = True,
    registry: Registry = CANDIDATES,
) -> dict[str, Any]:
    """Score every arm (resumable: scores already in ``out/scores.jsonl`` are kept)."""
    from tqdm import tqdm

    unknown = sorted((set(test) | set(candidates)) - set(registry))
    if unknown:
        raise ValueError(f"unknown candidate(s) {unknown}; known: {', '.join(registry)}")
    if not test:
        raise ValueError("name at least one change to test")
    if not set(test) <= set(candidates):
        candidates = list(dict.fromkeys([*candidates, *test]))
    out.mkdir(parents=True, exist_ok=True)
    pairs = design(test, candidates, envs, runs, seed)
    naive = naive_arms(candidates, envs, runs, seed)
    arms = {a.key: a for pair in pairs + naive for a in pair}
    store = out / "scores.jsonl"
    scores = {}
    if store.exists():
        scores = {r["key"]: r["score"] for r in map(json.loads, store.read_text().splitlines())}
    todo = [a for k, a in sorted(arms.items()) if k not in scores]
    with store.open("a") as f:
        for arm in tqdm(todo, desc="ablate", unit="run", disable=not progress):
            ov = overrides(arm.changes, candidates, registry)
            scores[arm.key] = float(score_fn(arm, ov))
            f.write(
                json.dumps(
                    {
                        "key": arm.key,
                        "env": arm.env,
                        "run": arm.run,
                        "seed": arm.seed,
                        "changes": list(arm.changes),
                        "overrides": ov,
                        "score": scores[arm.key],
                    }
                )
                + "\n"
            )
            f.flush()
    result = {
        "test": list(test),
        "candidates": list(candidates),
        "envs": list(envs),
        "runs": runs,
        "seed": seed,
        "design": [[a.key, b.key] for a, b in pairs],
        "naive_design": [[a.key, b.key] for a, b in naive],
        "analysis": analyse(pairs, naive, scores, candidates, test),
    }
    (out / "study.json").write_text(json.dumps(result, indent=2) + "\n")
    (out / "report.md").write_text(report(result) + "\n")
    plot_effects(result, out / "effects.png")
    return result


def training_score_fn(base, out: Path) -> Callable[[Arm, dict[str, Any]], float]:
    """Score = the trained θ's mean return on the protocol's evaluation seeds (``base``: a
    TrainConfig whose env, ES and budget the arms share)."""
    from dataclasses import replace

    from udssc_bench.es.strategy import ESConfig
    from udssc_bench.es.train import train

    def score(arm: Arm, ov: dict[str, Any]) -> float:
        es = {k[3:]: v for k, v in ov.items() if k.startswith("es.")}
        env = {k[4:]: v for k, v in ov.items() if k.startswith("env.")}
        cfg = replace(
            base,
            env=arm.env,
            seed=arm.seed,
            out=str(out / "runs" / arm.key),
            es=ESConfig(**{**base.es.to_dict(), **es}),
            env_config={**base.env_config, **env},
            progress=False,
            resume=(out / "runs" / arm.key).exists(),
        )
        folder = train(cfg)
        return json.loads((folder / "policy.json").read_text())["evaluation"]["policy_mean"]

    return score


def report(result: dict[str, Any]) -> str:
    """A markdown report: the randomised effect next to the naive one, per env and pooled."""
    t = " + ".join(result["test"])
    lines = [
        f"# Ablation of {t}",
        "",
        f"Candidates: {', '.join(result['candidates'])}; {result['runs']} paired runs per "
        f"env; companions drawn per run with probability ½ (seed {result['seed']}).",
        "",
        "| env | randomised effect | 95 % CI | p (sign flip) | naive before/after | naive p |",
        "|---|---|---|---|---|---|",
    ]
    for env, a in result["analysis"].items():
        r, n = a["randomised"], a["naive"]
        lo, hi = r["ci95"]
        cells = [
            f"{r['effect']:+.2f}",
            f"[{lo:+.2f}, {hi:+.2f}]",
            f"{r['p_value']:.3f}",
            f"{n['effect']:+.2f}",
            f"{n['p_value']:.3f}",
        ]
        lines.append(f"| {env} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "Effect of the tested change conditional on each companion (pooled):",
        "",
        "| companion | with it | without it |",
        "|---|---|---|",
    ]
    for c, v in result["analysis"]["all"]["conditional_on_companion"].items():
        w = "–" if v["with"] is None else f"{v['with']:+.2f}"
        wo = "–" if v["without"] is None else f"{v['without']:+.2f}"
        lines.append(f"| {c} | {w} | {wo} |")
    return "\n".join(lines)


def plot_effects(result: dict[str, Any], path: Path) -> None:
    """Randomised vs naive effect with 95 % intervals, per env."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    envs = list(result["analysis"])
    fig, ax = plt.subplots(figsize=(6, 0.6 * len(envs) + 1.6), dpi=110)
    for i, env in enumerate(envs):
        for off, kind, color in ((-0.15, "randomised", "tab:blue"), (0.15, "naive", "tab:orange")):
            s = result["analysis"][env][kind]
            lo, hi = s["ci95"]
            err = None if np.isnan(lo) else [[s["effect"] - lo], [hi - s["effect"]]]
            ax.errorbar(
                s["effect"],
                i + off,
                xerr=err,
                fmt="o",
                color=color,
                label=kind if i == 0 else None,
                capsize=3,
            )
    ax.axvline(0, color="k", lw=0.8)
    ax.set_yticks(range(len(envs)), envs)
    ax.set_xlabel("effect on the evaluation score")
    ax.set_title("effect of " + " + ".join(result["test"]))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
