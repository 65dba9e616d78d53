"""Comparison peers: the tools motion compressors already use (Blender, uniform and FITPACK splines)."""

from .blender import BlenderResult, blender_decimate, blender_decimate_many
from .spline import fitpack, fitpack_channels, uniform_lsq, uniform_spline, uniform_times

__all__ = ["BlenderResult", "blender_decimate", "blender_decimate_many", "fitpack", "fitpack_channels",
           "uniform_lsq", "uniform_spline", "uniform_times"]
