"""The contract of an observation type, and the per-agent history of its frames."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces


class ObservationType:
    """Builds one frame per agent whenever the env samples (every ``frame_interval_s``); the env
    keeps the last :attr:`history` frames of each agent, stacked on the last axis.

    Subclasses set :attr:`frame_shape` (channel axis last), :attr:`dtype`, :attr:`low`,
    :attr:`high` and :attr:`history` from the config, and implement :meth:`frames`, which may read
    the env (poses, speeds, leaders, SUMO queries) but never change it.
    """

    name: ClassVar[str]
    frame_shape: tuple[int, ...]
    dtype: Any
    low: float | np.ndarray
    high: float | np.ndarray
    history: int = 1

    def __init__(self, cfg) -> None:
        self.cfg = cfg

    @property
    def shape(self) -> tuple[int, ...]:
        """One observation: the frame shape with ``history`` frames on the last axis."""
        *spatial, channels = self.frame_shape
        return (*spatial, channels * self.history)

    def space(self) -> spaces.Box:
        """The Box every agent's observation lives in."""
        low, high = np.asarray(self.low), np.asarray(self.high)
        if low.ndim:  # per-channel bounds, repeated for each frame of the history
            low, high = np.tile(low, self.history), np.tile(high, self.history)
            low = np.broadcast_to(low, self.shape).astype(self.dtype)
            high = np.broadcast_to(high, self.shape).astype(self.dtype)
            return spaces.Box(low, high, self.shape, self.dtype)
        return spaces.Box(self.dtype(low), self.dtype(high), self.shape, self.dtype)

    def frames(self, env, rows: np.ndarray) -> np.ndarray:
        """One frame for each vehicle in ``rows`` (roster rows of agents), (A, *frame_shape)."""
        raise NotImplementedError


class FrameHistory:
    """The last ``k`` frames of each agent slot; an observation puts them on the last axis,
    oldest first (each frame's ``C`` channels kept together).

    The buffer is kept in observation order: a push shifts each slot's bytes by one frame (one
    contiguous move) and writes the new frame last, so an observation is a plain copy (a gather
    along the last axis costs ten times as much for a 100 × 100 × 5 raster).
    """

    def __init__(self, n_slots: int, frame_shape: tuple[int, ...], k: int, dtype) -> None:
        *spatial, self.c = frame_shape
        self.k = k
        self.buf = np.zeros((n_slots, *spatial, self.c * k), dtype=dtype)
        self._flat = self.buf.reshape(n_slots, -1)  # a view: each slot's values in memory order

    def fill_rows(self, rows: np.ndarray, first: np.ndarray) -> None:
        """Start the histories of some slots (rows (K,)) with their first frames (K, *frame)."""
        self.buf[rows] = np.concatenate([first] * self.k, axis=-1) if self.k > 1 else first

    def push(self, frame: np.ndarray, rows: np.ndarray | None = None) -> None:
        """Append one frame per agent (A, *frame), dropping the oldest; with ``rows`` (A,) only
        those slots get a frame (the others are not in the scene)."""
        c = self.c
        if self.k > 1:
            # Shifting the flat values by C moves frames 1…k−1 of every position to 0…k−2; the
            # last frame's place gets the next position's oldest frame until the write below.
            if rows is None:
                self._flat[:, :-c] = self._flat[:, c:]
            else:
                self._flat[rows, :-c] = self._flat[rows, c:]
        if rows is None:
            self.buf[..., -c:] = frame
        else:
            self.buf[rows, ..., -c:] = frame

    def observation(self, slot: int) -> np.ndarray:
        """A fresh array of the slot's frames, oldest first."""
        return self.buf[slot].copy()
