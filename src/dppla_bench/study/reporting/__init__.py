"""The reporting: the summary and the verdicts' judge, the README's generated numbers,
the workflow report, the per-gesture plots, the engine benchmark and the commit
comparison, and the reproduction paper (:mod:`.paper`).

The top layer of the study: it reads every layer below and nothing reads it.
"""
