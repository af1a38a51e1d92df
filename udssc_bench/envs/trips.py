"""The trips of an open scene's traffic (the city, the merge, the roundabout): who waits at an
entry, when each vehicle asked to enter, and the completed trips' travel times. Pure logic, no
SUMO; a scene keeps one :class:`TripLog` per episode and feeds it the env's events."""

from __future__ import annotations


class TripLog:
    """One episode's entries and trips; times are counted in SUMO steps (the env's clock)."""

    def __init__(self) -> None:
        self.pending: set[str] = set()  # queued at an entry, not inserted yet
        self._requested: dict[str, int] = {}  # clock when a vehicle asked to enter
        self.trips = 0
        self._steps = 0
        self._max_steps = 0

    def request(self, vid: str, clock: int) -> None:
        """``vid`` asked to enter at ``clock``."""
        self.pending.add(vid)
        self._requested[vid] = clock

    def events(self, departed: tuple[str, ...], arrived: tuple[str, ...], clock: int,
               counting: bool) -> None:  # fmt: skip
        """SUMO inserted ``departed`` and removed ``arrived`` this step; arrivals count as
        trips while ``counting`` (from the episode's start), from their request (a vehicle
        placed at reset had none: from clock 0)."""
        self.pending.difference_update(departed)
        if not counting:
            return
        for vid in arrived:
            steps = clock - self._requested.pop(vid, 0)
            self.trips += 1
            self._steps += steps
            self._max_steps = max(self._max_steps, steps)

    def mean_travel_time_s(self, dt_s: float) -> float | None:
        """The completed trips' mean travel time [s], None before the first."""
        return self._steps * dt_s / self.trips if self.trips else None

    def max_travel_time_s(self, dt_s: float) -> float:
        """The longest completed trip [s], 0 before the first."""
        return self._max_steps * dt_s
