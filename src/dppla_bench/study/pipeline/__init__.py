"""The workflow's plumbing: the config and its sheet, the per-gesture stages, the runs
of an invocation and their sweeps, the tables' writers and the timed command.

It stands above :mod:`..science` (a stage calls a science function) and below the
analyses and the reporting.
"""
