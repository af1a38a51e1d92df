"""The scenes: one short module per scene on top of :mod:`udssc_bench.envs.base`."""
