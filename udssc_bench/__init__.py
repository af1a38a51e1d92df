"""udssc-bench: mixed-autonomy traffic control from pixels on SUMO (Circle, Cross, UDSSC)."""

from importlib.metadata import PackageNotFoundError, version

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.gymnasium_env import register_gymnasium
from udssc_bench.registry import ENVS, make, parallel_env

try:
    __version__ = version("udssc-bench")
except PackageNotFoundError:  # pragma: no cover - running from a bare checkout
    __version__ = "0.0.0+unknown"

register_gymnasium()

__all__ = ["ENVS", "ConfigError", "EnvConfig", "__version__", "make", "parallel_env"]
