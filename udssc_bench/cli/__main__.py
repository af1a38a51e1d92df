"""``python -m udssc_bench.cli``."""

import sys

from udssc_bench.cli import main

sys.exit(main())
