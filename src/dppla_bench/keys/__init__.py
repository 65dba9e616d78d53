"""Keys: the public selection facade and what is built on the methods.

One entry point for the keys of every method and curve
(:func:`.selection.select_targets`: by count or by error bound), over the
primitive that gives exactly ``M`` keys (:mod:`.core`) and the error-bounded
search (:mod:`.error_bounded`); the reconstructions themselves
(:mod:`.reconstruct`). Built on :mod:`dppla_bench.methods`.
"""
