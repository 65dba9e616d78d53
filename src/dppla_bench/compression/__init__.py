"""Compression: the schemes of the rate-distortion study and the peers they are measured against.

:mod:`.rate_distortion` holds the schemes (DPPLA's keyed and knot-density schemes, and
the peers) and measures each at equal stored floats; :mod:`.peers` holds what motion
compressors already use (Blender's Decimate, uniform and FITPACK splines). The package
stands above :mod:`dppla_bench.keys` (the schemes are made of keys and splines) and
below the study.
"""
