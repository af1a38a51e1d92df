import math

import numpy as np
import pytest

from udssc_bench.observations.base import FrameHistory
from udssc_bench.raster import (
    BACKGROUND,
    EGO,
    ROAD,
    VEHICLE,
    EgoRasterizer,
    RoadMap,
    footprints,
)

PPM = 2.0


def blank_map(spot_xy=None) -> RoadMap:
    """A 100 m × 100 m map (x 0..100, y 0..100) with a small road patch at ``spot_xy``."""
    img = np.zeros((201, 201), np.uint8)
    road = RoadMap(image=img, x0_m=0.0, y0_m=100.0, px_per_m=PPM)
    if spot_xy is not None:
        col, row = np.round(road.world_to_px(np.array(spot_xy))).astype(int)
        img[row - 1 : row + 2, col - 1 : col + 2] = ROAD
    return road


def scene(heading_deg, others_xy):
    """Ego body centred at (50, 50) with a heading; others heading the same way."""
    th = math.radians(heading_deg)
    fwd = np.array([math.sin(th), math.cos(th)])
    centres = np.array([[50.0, 50.0], *others_xy])
    front = centres + 2.5 * fwd
    heading = np.full(len(centres), th)
    c, corners = footprints(front, heading, 5.0, 1.8)
    assert np.allclose(c, centres)
    return c, corners, heading


@pytest.mark.parametrize(
    "heading_deg, other, expect_du_dv",
    [
        (0, (50.0, 60.0), (0, -20)),  # heading north, 10 m north → 20 px above the centre
        (0, (60.0, 50.0), (20, 0)),  # heading north, 10 m east → to the right
        (90, (60.0, 50.0), (0, -20)),  # heading east, 10 m east → ahead (up)
        (90, (50.0, 40.0), (20, 0)),  # heading east, 10 m south → to the right
        (180, (50.0, 40.0), (0, -20)),  # heading south, 10 m south → ahead
    ],
)
def test_vehicles_are_drawn_where_they_are(heading_deg, other, expect_du_dv):
    ras = EgoRasterizer(blank_map(), 25.0, 5.0, 1.8)
    centres, corners, heading = scene(heading_deg, [other])
    img = ras.render(0, centres, corners, heading)
    c = ras.c
    u, v = c + expect_du_dv[0], c + expect_du_dv[1]
    assert img[int(round(v)), int(round(u))] == VEHICLE
    assert np.allclose(ras.to_pixel(centres[0], heading[0], np.array(other)), [u, v])
    # the other vehicle is 5 m long along the ego's view direction of its heading
    ys, xs = np.nonzero(img == VEHICLE)
    assert abs(xs.mean() - u) < 0.6 and abs(ys.mean() - v) < 0.6
    assert img[int(c), int(c)] == EGO
    assert img[0, 0] == BACKGROUND and img[0, -1] == BACKGROUND  # outside the disc


@pytest.mark.parametrize("heading_deg, du_dv", [(0, (20, 0)), (90, (0, -20)), (270, (0, 20))])
def test_map_rotates_with_the_heading(heading_deg, du_dv):
    ras = EgoRasterizer(blank_map(spot_xy=(60.0, 50.0)), 25.0, 5.0, 1.8)
    centres, corners, heading = scene(heading_deg, [])
    img = ras.render(0, centres, corners, heading)
    ys, xs = np.nonzero(img == ROAD)
    assert xs.size > 0
    assert abs(xs.mean() - (ras.c + du_dv[0])) <= 1.0 and abs(ys.mean() - (ras.c + du_dv[1])) <= 1.0


def test_far_vehicles_are_not_drawn_and_ego_has_its_own_level():
    ras = EgoRasterizer(blank_map(), 25.0, 5.0, 1.8)
    centres, corners, heading = scene(0, [(50.0, 90.0)])  # 40 m away, outside the 25 m disc
    img = ras.render(0, centres, corners, heading)
    assert not (img == VEHICLE).any()
    assert (img == EGO).sum() == 10 * 4  # 5 m × 1.8 m at 2 px/m, on whole pixels
    assert len({BACKGROUND, ROAD, VEHICLE, EGO}) == 4


def test_frame_history_keeps_newest_last_and_fills_with_the_first_frame():
    h = FrameHistory(n_slots=2, frame_shape=(4, 4, 1), k=3, dtype=np.uint8)
    first = np.stack([np.full((4, 4, 1), 1, np.uint8), np.full((4, 4, 1), 9, np.uint8)])
    h.fill_rows(np.arange(2), first)
    assert h.observation(0).shape == (4, 4, 3)
    assert (h.observation(0) == 1).all() and (h.observation(1) == 9).all()
    for k in (2, 3, 4, 5):
        h.push(np.stack([np.full((4, 4, 1), k, np.uint8)] * 2))
    obs = h.observation(0)
    assert [int(obs[0, 0, i]) for i in range(3)] == [3, 4, 5]
    obs[...] = 0  # observations are copies: the history is untouched
    assert int(h.observation(0)[0, 0, 2]) == 5


def test_road_map_from_the_circle_net():
    from udssc_bench.sim.networks import circle_net

    net, _ = circle_net(260.0)
    road = RoadMap.from_net(net, PPM, 30.0)
    r = 260.0 / (2 * math.pi)
    for ang in np.linspace(0, 2 * math.pi, 16, endpoint=False):
        col, row = np.round(road.world_to_px(np.array([r * math.cos(ang), r * math.sin(ang)])))
        assert road.image[int(row), int(col)] == ROAD
    col, row = np.round(road.world_to_px(np.array([0.0, 0.0])))
    assert road.image[int(row), int(col)] == BACKGROUND  # the ring's centre is no road


def test_compiled_and_numpy_views_are_the_same_pixels(monkeypatch):
    from udssc_bench import kernels

    rng = np.random.default_rng(3)
    img = rng.choice(np.array([BACKGROUND, ROAD], np.uint8), size=(201, 201))
    road = RoadMap(image=img, x0_m=0.0, y0_m=100.0, px_per_m=PPM)
    ras = EgoRasterizer(road, radius_m=25.0, length_m=5.0, width_m=1.8)
    scenes = []
    for _ in range(30):
        n = int(rng.integers(2, 40))
        heading = rng.uniform(-np.pi, np.pi, n)
        c, corners = footprints(rng.uniform(20, 80, (n, 2)), heading, 5.0, 1.8)
        egos = rng.choice(n, size=int(rng.integers(2, min(n, 6) + 1)), replace=False)
        scenes.append((egos, c, corners, heading))

    def draw():
        return np.stack(
            [
                ras.render(int(ego), c, corners, heading)
                for egos, c, corners, heading in scenes
                for ego in egos
            ]
        )

    default = draw()  # compiled when numba is installed
    monkeypatch.setattr(kernels, "_KERNELS", {"view": None})  # numpy only
    assert np.array_equal(draw(), default)
    assert (default == VEHICLE).any() and (default == ROAD).any()  # dense enough to matter


def test_views_drawn_from_the_visible_subset_match_views_of_every_vehicle(monkeypatch):
    """The env reads headings and footprints only for the ``visible`` vehicles: the pixels must be
    those drawn from every vehicle, on crowded random scenes, compiled and numpy alike."""
    from udssc_bench import kernels

    rng = np.random.default_rng(3)
    ras = EgoRasterizer(blank_map(), 20.0, 5.0, 1.8)
    left_out = drawn = 0
    for trial in range(40):
        n = int(rng.integers(2, 80))
        front = rng.uniform(0, 100, (n, 2))
        heading = rng.uniform(-np.pi, np.pi, n)
        egos = rng.choice(n, size=int(rng.integers(1, min(n, 5) + 1)), replace=False)
        c, corners = footprints(front, heading, 5.0, 1.8)
        seen = ras.visible(front, egos)
        assert set(egos.tolist()) <= set(seen.tolist()) and np.all(np.diff(seen) > 0)
        if trial % 2:
            monkeypatch.setattr(kernels, "_KERNELS", {"near": None})
            assert np.array_equal(ras.visible(front, egos), seen)
            monkeypatch.undo()
        cs, corners_s = footprints(front[seen], heading[seen], 5.0, 1.8)
        left_out += n - len(seen)
        for ego, at in zip(egos, np.searchsorted(seen, egos), strict=True):
            full = ras.render(int(ego), c, corners, heading)
            drawn += int(np.count_nonzero(full == VEHICLE) > 0)
            assert np.array_equal(ras.render(int(at), cs, corners_s, heading[seen]), full)
    assert left_out > 100 and drawn > 20  # vehicles were left out, and others were drawn
