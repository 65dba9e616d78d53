"""Analyses across gestures and configs: the sensitivity of the verdicts, the time-scale
law and the compression study's summary table.

They run the science through the pipeline's stages; the reporting reads their tables.
"""
