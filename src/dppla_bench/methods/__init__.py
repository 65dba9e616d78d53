"""Target-selection methods, one per module, each ``select(Xc, n_targets, **options)``.

``Xc`` is a validated, mean-centred float64 ``(n, d)`` array; each returns sorted
int64 sample indices, exactly ``n_targets`` of them, both end-points included.
"""
