"""Checking the agents' actions: one finite acceleration correction a₊ [m/s²] per live agent."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np


class ActionError(ValueError):
    """An action is missing, of the wrong shape, or not a finite number."""


def parse_actions(
    actions: Mapping[str, Any], agents: Sequence[str], low: float, high: float
) -> np.ndarray:
    """The corrections of ``agents`` (A,) [m/s²], clipped to [low, high].

    Every live agent needs an action of one finite number, and every action must belong to a
    live agent: one for an id that left, has not entered, or never existed is a bug in the
    caller's loop (build the dict from ``env.agents``), not something to drop silently.
    """
    if not isinstance(actions, Mapping):
        raise ActionError(f"actions must be a dict {{agent: a₊}}, got {type(actions).__name__}")
    stray = [a for a in actions if a not in set(agents)]
    if stray:
        raise ActionError(
            f"action(s) for {stray}, which are not live agents; the live agents "
            f"are {list(agents)} (build the actions from env.agents)"
        )
    out = np.empty(len(agents))
    for k, agent in enumerate(agents):
        if agent not in actions:
            raise ActionError(
                f"no action for live agent {agent!r}; give one for each of {list(agents)}"
            )
        x = actions[agent]
        if type(x) is np.ndarray and x.shape == (1,) and x.dtype.kind == "f":  # the usual case
            value = float(x[0])
            if math.isfinite(value):
                out[k] = value
                continue
        try:
            arr = np.asarray(actions[agent], dtype=float).reshape(-1)
        except (TypeError, ValueError) as exc:
            raise ActionError(
                f"action of {agent!r} is {actions[agent]!r}, not a number: a₊ is "
                "an acceleration correction in m/s², shape (1,)"
            ) from exc
        if arr.size != 1:
            raise ActionError(
                f"action of {agent!r} has {arr.size} values; expected one "
                "acceleration correction a₊ [m/s²] (shape (1,))"
            )
        if not math.isfinite(arr[0]):
            raise ActionError(
                f"action of {agent!r} is {arr[0]}: a₊ must be a finite "
                "acceleration in m/s² (check the policy for NaN/inf)"
            )
        out[k] = arr[0]
    return np.minimum(np.maximum(out, low), high)  # np.clip's dispatch costs more
