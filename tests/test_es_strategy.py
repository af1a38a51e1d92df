"""The ES core without SUMO: noise, shaping, optimiser, and that it solves small problems."""

import numpy as np
import pytest

from udssc_bench.es.strategy import ESConfig, OpenAIES, centered_ranks, fitness, noise


def test_noise_is_regenerated_from_seeds():
    a = noise(1, 2, 3, 1000)
    assert a.dtype == np.float32 and np.array_equal(a, noise(1, 2, 3, 1000))
    assert not np.array_equal(a, noise(1, 2, 4, 1000))
    assert abs(a.std() - 1.0) < 0.1


def test_centered_ranks():
    r = centered_ranks(np.array([10.0, -3.0, 5.0, 100.0]))
    assert np.allclose(r, [1 / 6, -0.5, -1 / 6, 0.5])
    assert centered_ranks(np.array([4.0])).tolist() == [0.0]


def test_collisions_rank_below_every_clean_episode():
    u = fitness(np.array([300.0, 50.0, 400.0, 10.0]), np.array([False, False, True, False]), True)
    assert u[2] == u.min()  # the 400 with a crash is last
    assert u[0] == u.max() and u[1] > u[3]


def quadratic_es(**kw):
    target = np.linspace(-1, 1, 20).astype(np.float32)
    cfg = ESConfig(sigma=0.1, lr=0.05, pairs=16, l2=0.0, **kw)
    es = OpenAIES(np.zeros(20, np.float32), cfg, seed=0)
    for _ in range(300):
        cands = es.ask()
        returns = np.array([-np.sum((es.params(c) - target) ** 2) for c in cands])
        es.tell(cands, returns)
    return np.linalg.norm(es.theta - target) / np.linalg.norm(target)


@pytest.mark.parametrize(
    "kw", [{}, {"optimizer": "sgd"}, {"antithetic": False}, {"centered_ranks": False}]
)
def test_solves_a_quadratic(kw):
    start = 1.0
    assert quadratic_es(**kw) < 0.15 * start


def test_solves_a_small_control_task():
    """Linear feedback u = k·[x, v] that brings a point mass to rest at 0 from x = 1."""

    def episode(theta):
        x, v, cost = 1.0, 0.0, 0.0
        for _ in range(50):
            u = float(np.clip(theta[0] * x + theta[1] * v, -2, 2))
            v += 0.1 * u
            x += 0.1 * v
            cost += x * x + 0.01 * u * u
        return -cost

    es = OpenAIES(np.zeros(2, np.float32), ESConfig(sigma=0.2, lr=0.1, pairs=8, l2=0.0), seed=3)
    start = episode(es.theta)
    for _ in range(150):
        cands = es.ask()
        es.tell(cands, np.array([episode(es.params(c)) for c in cands]))
    assert episode(es.theta) > 0.5 * start  # cost at least halved (returns are negative)
    assert es.theta[0] < 0 and es.theta[1] < 0  # negative feedback on position and speed


def test_same_seed_same_trajectory_and_l2_shrinks():
    def run(seed, l2=0.0):
        es = OpenAIES(np.ones(5, np.float32), ESConfig(pairs=2, l2=l2), seed=seed)
        for _ in range(5):
            cands = es.ask()
            es.tell(cands, np.array([float(es.params(c).sum()) for c in cands]))
        return es.theta

    assert np.array_equal(run(1), run(1)) and not np.array_equal(run(1), run(2))
    cfg = ESConfig(pairs=2, l2=1.0)
    es = OpenAIES(np.ones(5, np.float32), cfg, seed=0)
    cands = es.ask()
    es.tell(cands, np.zeros(len(cands)))  # flat returns: only the L2 term acts
    assert (es.theta < 1.0).all()


def test_bad_config():
    with pytest.raises(ValueError):
        ESConfig(eval_prob=2.0)
    with pytest.raises(ValueError):
        ESConfig(optimizer="rmsprop")


def test_the_multiplier_grows_while_the_cost_exceeds_its_limit_and_returns_to_zero():
    from udssc_bench.es.lagrange import Lagrangian, episode_cost

    lag = Lagrangian(limit=2.0, lr=0.5)
    assert [lag.update(c) for c in (4.0, 4.0, 1.0, 0.0, 0.0)] == [1.0, 2.0, 1.5, 0.5, 0.0]
    np.testing.assert_array_equal(lag.penalised([10.0, 10.0], [1.0, 3.0]), [10.0, 10.0])
    lag.value = 2.0
    np.testing.assert_array_equal(lag.penalised([10.0, 10.0], [1.0, 3.0]), [8.0, 4.0])
    assert episode_cost({"conflict_agent_s": 1.5}, collided=True) == 11.5


def constrained_es(cost_limit):
    """Maximise the sum of θ (20,) while each episode costs the sum of its positive part: an
    unconstrained ES grows θ without end; a constrained one oscillates about the limit (primal-
    dual dynamics), its cost near the limit on average. Returns (ES, the population's mean cost
    per iteration)."""
    cfg = ESConfig(sigma=0.1, lr=0.05, pairs=16, l2=0.0, cost_limit=cost_limit, lagrange_lr=0.5)
    es = OpenAIES(np.zeros(20, np.float32), cfg, seed=0)
    mean_costs = []
    for _ in range(600):
        cands = es.ask()
        thetas = [es.params(c) for c in cands]
        returns = np.array([t.sum() for t in thetas])
        costs = np.array([np.maximum(t, 0).sum() for t in thetas])
        es.tell(cands, returns, costs=costs)
        mean_costs.append(costs.mean())
    return es, np.array(mean_costs)


def test_constrained_es_keeps_its_cost_near_the_limit_where_plain_es_does_not():
    plain, plain_costs = constrained_es(None)
    held, held_costs = constrained_es(2.0)
    assert plain_costs[-100:].mean() > 40.0
    assert 1.0 < held_costs[-400:].mean() < 3.0  # the limit is 2, on average
    with pytest.raises(ValueError, match="needs the episodes' costs"):
        held.tell(held.ask(), np.zeros(32))
    with pytest.raises(ValueError, match="cost_limit ≥ 0"):
        ESConfig(cost_limit=-1.0)
