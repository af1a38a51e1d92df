"""OpenAI-style evolution strategies, functional and SUMO-free.

Salimans, Ho, Chen, Sidor & Sutskever (2017), "Evolution Strategies as a Scalable Alternative to
Reinforcement Learning", arXiv:1703.03864, and its starter code: antithetic pairs θ ± σ·εᵢ,
centred-rank fitness shaping over all returns, gradient g = Σᵢ (uᵢ⁺ − uᵢ⁻)·εᵢ / (2n) (σ folded into
the step size, as in the starter code), Adam on −g + λ·θ (L2). Noise vectors are regenerated from
(seed, iteration, index): no noise table is stored or shipped.

Shapes: θ (d,) float32; an iteration has ``population`` candidates; returns (population,).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from udssc_bench.es.lagrange import Lagrangian
from udssc_bench.es.noise import CandidateNoise, noise


@dataclass(frozen=True)
class ESConfig:
    """ES hyper-parameters (defaults: the seed paper's)."""

    sigma: float = field(default=0.01, metadata={"help": "noise standard deviation σ"})
    lr: float = field(default=0.01, metadata={"help": "optimiser step size"})
    pairs: int = field(
        default=8, metadata={"help": "antithetic pairs per iteration (population 2·pairs)"}
    )
    l2: float = field(default=0.005, metadata={"help": "L2 coefficient λ on θ"})
    eval_prob: float = field(
        default=0.05, metadata={"help": "chance per candidate of an extra episode of θ itself"}
    )
    antithetic: bool = field(
        default=True, metadata={"help": "mirror each ε (off: 2·pairs independent samples)"}
    )
    centered_ranks: bool = field(
        default=True, metadata={"help": "centred-rank fitness shaping (off: z-scored returns)"}
    )
    optimizer: str = field(default="adam", metadata={"help": "adam or sgd (momentum 0.9)"})
    cost_limit: float | None = field(
        default=None,
        metadata={
            "help": "constrained ES: the allowed mean episode cost d (agent-seconds below the "
            "conflict TTC, + 10 per collision), kept by a Lagrange multiplier on the cost "
            "(udssc_bench.es.lagrange); None: plain ES"
        },
    )
    lagrange_lr: float = field(
        default=1.0, metadata={"help": "constrained ES: the multiplier's dual step size η"}
    )

    def __post_init__(self) -> None:
        if self.cost_limit is not None and not (self.cost_limit >= 0 and self.lagrange_lr > 0):
            raise ValueError("need cost_limit ≥ 0 and lagrange_lr > 0")
        if not (self.sigma > 0 and self.lr > 0 and self.pairs >= 1 and self.l2 >= 0):
            raise ValueError("need sigma > 0, lr > 0, pairs ≥ 1, l2 ≥ 0")
        if not 0.0 <= self.eval_prob <= 1.0:
            raise ValueError(f"eval_prob={self.eval_prob} is outside [0, 1]")
        if self.optimizer not in ("adam", "sgd"):
            raise ValueError(f"optimizer={self.optimizer!r}: use 'adam' or 'sgd'")

    @property
    def population(self) -> int:
        return 2 * self.pairs

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Candidate:
    """One perturbation of an iteration: θ + sign·σ·ε(index)."""

    index: int
    sign: float


def centered_ranks(x: np.ndarray) -> np.ndarray:
    """Ranks of ``x`` (ties broken by position) scaled to [−0.5, 0.5]; shape kept."""
    flat = np.asarray(x).ravel()
    ranks = np.empty(flat.size, dtype=np.float64)
    ranks[np.argsort(flat, kind="stable")] = np.arange(flat.size)
    if flat.size > 1:
        ranks = ranks / (flat.size - 1) - 0.5
    else:
        ranks[:] = 0.0
    return ranks.reshape(np.shape(x))


def fitness(returns: np.ndarray, collided: np.ndarray | None, ranked: bool) -> np.ndarray:
    """Shaped fitness (population,): collision episodes rank below every collision-free one."""
    r = np.asarray(returns, dtype=np.float64)
    if collided is not None and np.any(collided):
        # shift collided returns below the worst clean one; order among them kept
        c = np.asarray(collided, dtype=bool)
        r = np.where(c, r - (r.max() - r.min()) - 1.0 - np.abs(r).max(), r)
    if ranked:
        return centered_ranks(r)
    std = r.std()
    return (r - r.mean()) / std if std > 0 else np.zeros_like(r)


class Optimizer:
    """Adam (Kingma & Ba, 2015) or SGD with momentum 0.9, minimising a loss through ``step``."""

    def __init__(self, dim: int, kind: str, lr: float) -> None:
        self.kind, self.lr, self.t = kind, lr, 0
        self.m = np.zeros(dim, dtype=np.float32)
        self.v = np.zeros(dim, dtype=np.float32)

    def step(self, grad: np.ndarray) -> np.ndarray:
        """The parameter change (d,) for a loss gradient ``grad`` (d,)."""
        self.t += 1
        if self.kind == "sgd":
            self.m = 0.9 * self.m + 0.1 * grad
            return (-self.lr * self.m).astype(np.float32)
        b1, b2, eps = 0.9, 0.999, 1e-8
        self.m = b1 * self.m + (1 - b1) * grad
        self.v = b2 * self.v + (1 - b2) * grad * grad
        a = self.lr * np.sqrt(1 - b2**self.t) / (1 - b1**self.t)
        return (-a * self.m / (np.sqrt(self.v) + eps)).astype(np.float32)

    def state(self) -> dict[str, np.ndarray]:
        return {"m": self.m, "v": self.v, "t": np.array([self.t], dtype=np.int64)}

    def load(self, state: dict[str, np.ndarray]) -> None:
        self.m, self.v = state["m"].astype(np.float32), state["v"].astype(np.float32)
        self.t = int(state["t"][0])


class OpenAIES:
    """ask/tell ES over a flat parameter vector."""

    def __init__(self, theta: np.ndarray, cfg: ESConfig, seed: int) -> None:
        self.theta = np.asarray(theta, dtype=np.float32).copy()
        self.cfg, self.seed = cfg, seed
        self.opt = Optimizer(self.theta.size, cfg.optimizer, cfg.lr)
        self.lagrangian = (
            None if cfg.cost_limit is None else Lagrangian(cfg.cost_limit, cfg.lagrange_lr)
        )

    def ask(self) -> list[Candidate]:
        """This iteration's candidates (iteration = the optimiser's step count)."""
        if self.cfg.antithetic:
            return [Candidate(i, s) for i in range(self.cfg.pairs) for s in (1.0, -1.0)]
        return [Candidate(i, 1.0) for i in range(self.cfg.population)]

    def candidate_noise(self) -> CandidateNoise:
        """What a worker needs to rebuild this iteration's candidates from θ."""
        return CandidateNoise(self.seed, self.opt.t, self.cfg.sigma)

    def params(self, cand: Candidate) -> np.ndarray:
        """θ + sign·σ·ε for a candidate of the current iteration (d,)."""
        return self.candidate_noise()(self.theta, cand.index, cand.sign)

    def tell(
        self,
        cands: list[Candidate],
        returns: np.ndarray,
        collided: np.ndarray | None = None,
        costs: np.ndarray | None = None,
    ) -> dict[str, float]:
        """Update θ from the candidates' returns (P,) and, for constrained ES, their episode
        costs (P,) (:mod:`udssc_bench.es.lagrange`); returns step statistics."""
        extra = {}
        lag = self.lagrangian
        if lag is not None:
            if costs is None:
                raise ValueError("constrained ES (cost_limit set) needs the episodes' costs")
            extra["lagrange"] = lag.value  # the λ this iteration's fitness used
            returns = lag.penalised(returns, costs)
            lag.update(float(np.mean(costs)))
        u = fitness(returns, collided, self.cfg.centered_ranks)
        weights: dict[int, float] = {}
        for c, ui in zip(cands, u, strict=True):
            weights[c.index] = weights.get(c.index, 0.0) + c.sign * float(ui)
        g = np.zeros_like(self.theta)
        for index, w in weights.items():
            if w != 0.0:
                g += np.float32(w) * noise(self.seed, self.opt.t, index, self.theta.size)
        g /= len(cands)
        delta = self.opt.step(-g + self.cfg.l2 * self.theta)
        self.theta += delta
        return {
            "grad_norm": float(np.linalg.norm(g)),
            "update_ratio": float(np.linalg.norm(delta) / (np.linalg.norm(self.theta) + 1e-12)),
            **extra,
        }

    @property
    def iteration(self) -> int:
        return self.opt.t
