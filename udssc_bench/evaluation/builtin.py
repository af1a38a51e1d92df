"""The built-in drivers by name, one vocabulary for the command line, the worker pools and the
headroom map: ``idm`` (α = 0), the degenerate policies (:mod:`.degenerate`, each at its own α),
the privileged references (:mod:`udssc_bench.references`, α = 1, deciding every 0.1 s) and the
shield's own driver (α = 1, a₊ = +3 m/s², the bar a shielded entry is paired against)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from udssc_bench.evaluation.degenerate import DEGENERATE, EpisodeSeeded
from udssc_bench.evaluation.rollout import Policy, zero_policy
from udssc_bench.references import REFERENCES, ReferenceController

REFERENCE_INTERVAL_S = 0.1
"""the references decide every SUMO step (their published form)"""

SHIELD_DRIVER = "shield-driver"
"""floor it at full authority; behind a shield it drives at the shield's bound (the name
:data:`udssc_bench.scoring.protocol.SHIELD_DRIVER` scores)"""
SHIELD_DRIVER_A_PLUS = 3.0
"""its correction every decision [m/s²], the top of the action bounds"""


@dataclass(frozen=True)
class Builtin:
    """What a built-in driver needs from the env it plays in."""

    name: str
    alpha: float
    action_interval_s: float | None
    """the decision interval it must run at (None: the env's)"""
    what: str


BUILTINS: dict[str, Builtin] = {
    "idm": Builtin("idm", 0.0, None, "plain IDM"),
    **{n: Builtin(n, d.alpha, None, d.what) for n, d in DEGENERATE.items()},
    **{n: Builtin(n, 1.0, REFERENCE_INTERVAL_S, "privileged reference") for n in REFERENCES},
    SHIELD_DRIVER: Builtin(
        SHIELD_DRIVER, 1.0, None, "α = 1, a₊ = +3: floor it (behind a shield: the shield's driver)"
    ),
}


def builtin_policy(name: str, env, u_mps: float = 4.5) -> Policy:
    """The policy of built-in driver ``name`` for ``env`` (any episode it plays; ``u_mps``:
    FollowerStopper's command speed U)."""
    if name == "idm":
        return zero_policy
    if name in DEGENERATE:
        return EpisodeSeeded(env, name)
    if name in REFERENCES:
        return ReferenceController(env, name, u_mps=u_mps)
    if name == SHIELD_DRIVER:
        value = np.full(1, SHIELD_DRIVER_A_PLUS, dtype=np.float32)
        return lambda obs: dict.fromkeys(obs, value)
    raise KeyError(f"no built-in driver {name!r}; known: {', '.join(BUILTINS)}")
