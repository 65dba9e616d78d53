"""Tables of the study: byte-stable CSV output and concatenation."""

from __future__ import annotations

import os
from collections.abc import Iterable

import pandas as pd

from ...utils import atomic_write


def write_csv(df: pd.DataFrame, path: str | os.PathLike, float_format: str = "%.10g") -> None:
    """Write a table atomically, with a fixed float format (byte-stable).

    Parameters
    ----------
    df : pandas.DataFrame
    path : str or path-like
    float_format : str
    """
    with atomic_write(path, suffix=".csv") as tmp:
        df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")


def concat_csv(paths: Iterable[str | os.PathLike]) -> pd.DataFrame:
    """The rows of several tables with the same columns, in order.

    Parameters
    ----------
    paths : iterable of str or path-like
        CSV files.

    Returns
    -------
    pandas.DataFrame
    """
    return pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)
