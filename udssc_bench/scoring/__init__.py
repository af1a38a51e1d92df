"""The leaderboard: the protocol (tracks, seeds), submissions and their checked fields, scoring,
results files, the published table and site, pictures and the baseline entries."""
