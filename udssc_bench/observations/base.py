"""The contract of an observation type, and the per-agent history of its frames."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces


class ObservationType:
    """Builds one frame per agent whenever the env samples (every ``frame_interval_s``); the env
    keeps the last :attr:`history` frames of each agent, stacked on the last axis.

    Subclasses set :attr:`frame_shape` (channel axis last), :attr:`dtype`, :attr:`low`,
    :attr:`high` and :attr:`history` from the config, and implement :meth:`frames`, which reads
    the env's read-only view (roster, speeds, leaders, SUMO's pose queries) and changes nothing.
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

    def frames(self, view, rows: np.ndarray) -> np.ndarray:
        """One frame for each vehicle in ``rows`` (roster rows of agents), (A, *frame_shape), read
        from the env's read-only ``view`` (:class:`udssc_bench.envs.view.EnvView`)."""
        raise NotImplementedError


class FrameHistory:
    """The last ``k`` frames of each agent slot; an observation puts them on the last axis,
    oldest first (each frame's ``C`` channels kept together).

    Kept in observation order, so an observation is one plain copy (a gather along the last
    axis costs ten times as much for a 100 × 100 × 5 raster). Two buffers take turns: a push
    moves each pushed slot's values one frame down into the other buffer (one contiguous copy)
    and writes the new frame last. A slot that a push leaves out holds stale frames after it:
    it must be started again (:meth:`fill_rows`) before it is read, and reading it before that
    raises (the env never reads the slots of agents that left or have not entered).
    """

    def __init__(self, n_slots: int, frame_shape: tuple[int, ...], k: int, dtype) -> None:
        *spatial, self.c = frame_shape
        self.k = k
        self._bufs = [np.zeros((n_slots, *spatial, self.c * k), dtype=dtype) for _ in range(2)]
        self._flats = [b.reshape(n_slots, -1) for b in self._bufs]  # views, memory order
        self._cur = 0
        self._valid = np.zeros(n_slots, dtype=bool)  # slots whose current frames are theirs

    @property
    def buf(self) -> np.ndarray:
        """The current frames of every slot, (n_slots, *spatial, C·k)."""
        return self._bufs[self._cur]

    def fill_rows(self, rows: np.ndarray, first: np.ndarray) -> None:
        """Start the histories of some slots (rows (K,)) with their first frames (K, *frame)."""
        self.buf[rows] = np.concatenate([first] * self.k, axis=-1) if self.k > 1 else first
        self._valid[rows] = True

    def push(self, frame: np.ndarray, rows: np.ndarray | None = None) -> None:
        """Append one frame per agent (A, *frame), dropping the oldest; with ``rows`` (A,) only
        those slots get a frame (the others are not in the scene)."""
        c, nxt = self.c, 1 - self._cur
        src, dst = self._flats[self._cur], self._flats[nxt]
        if rows is None:
            if self.k > 1:
                dst[:, :-c] = src[:, c:]  # frames 1…k−1 of every position move to 0…k−2
            self._bufs[nxt][..., -c:] = frame
            self._valid[:] = True
        else:
            if self.k > 1:
                for r in rows.tolist():
                    dst[r, :-c] = src[r, c:]
            self._bufs[nxt][rows, ..., -c:] = frame
            valid = np.zeros_like(self._valid)
            valid[rows] = self._valid[rows]  # a slot never started stays so
            self._valid = valid
        self._cur = nxt

    def observation(self, slot: int) -> np.ndarray:
        """A fresh array of the slot's frames, oldest first."""
        if not self._valid[slot]:
            raise RuntimeError(
                f"slot {slot} has no current frames: it was left out of a push "
                "or never started (fill_rows it first)"
            )
        return self.buf[slot].copy()
