"""Comparison peers: the tools motion compressors already use (Blender, splines)."""

from .blender import BlenderResult, blender_decimate
from .spline import uniform_spline

__all__ = ["BlenderResult", "blender_decimate", "uniform_spline"]
