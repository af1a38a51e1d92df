import pytest

import udssc_bench


@pytest.fixture
def make_env():
    """Build envs and close them after the test (a second live env would run on TraCI)."""
    made = []

    def _make(env_id, **config):
        env = udssc_bench.make(env_id, **config)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()
