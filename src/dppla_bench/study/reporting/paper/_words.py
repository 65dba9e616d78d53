"""How the paper words its numbers: every leaf of ``values.json`` is a string made here.

Numbers are written as ``results/summary.md`` writes them (three decimals for a
statistic and its interval, three significant digits for a p value), so that the
PDF's text can be checked against the summary.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np


def finite(x: Any) -> bool:
    try:
        return bool(np.isfinite(float(x)))
    except (TypeError, ValueError):
        return False


def num(x: Any, fmt: str = "{:.3f}") -> str:
    """``x`` formatted, "n/a" when missing or not finite (as the summary writes it)."""
    return fmt.format(float(x)) if finite(x) else "n/a"


def p_value(x: Any) -> str:
    return num(x, "{:.3g}")


def signed(x: Any) -> str:
    return num(x, "{:+.3f}")


def bracket(low: Any, high: Any, fmt: str = "{:.3f}") -> str:
    return f"[{num(low, fmt)}, {num(high, fmt)}]"


def rate(x: Any) -> str:
    return num(x, "{:.2f}")


def mm(x: Any, digits: int = 2) -> str:
    """Metres as millimetres."""
    return num(float(x) * 1000.0, f"{{:.{digits}f}}") if finite(x) else "n/a"


def percent(x: Any) -> str:
    return num(100.0 * float(x), "{:.0f}") + "%" if finite(x) else "n/a"


def share(x: Any) -> str:
    """A share of the raw floats: ``5%``, ``0.5%``."""
    return f"{100.0 * float(x):g}%" if finite(x) else "n/a"


def span(values: Iterable[Any], fmt: str = "{:.3f}") -> str:
    """``lo to hi`` of the finite values (one value alone; "n/a" if none)."""
    v = [float(x) for x in values if finite(x)]
    if not v:
        return "n/a"
    lo, hi = fmt.format(min(v)), fmt.format(max(v))
    return lo if lo == hi else f"{lo} to {hi}"


def plural(n: int, word: str, many: str | None = None) -> str:
    """``1 gesture``, ``2 gestures``."""
    return f"{n} {word if n == 1 else (many or word + 's')}"


def listing(items: Sequence[str], empty: str = "no one", conj: str = "and") -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    items = [str(i) for i in items]
    if not items:
        return empty
    if len(items) == 1:
        return items[0]
    return f"{', '.join(items[:-1])} {conj} {items[-1]}"


def seconds(s: Any) -> str:
    """A duration: ``42 s``, ``7.3 min`` or ``1.2 h``."""
    if not finite(s):
        return "n/a"
    s = float(s)
    if s < 120:
        return f"{s:.0f} s"
    return f"{s / 60:.1f} min" if s < 7200 else f"{s / 3600:.1f} h"


def plain(markdown: str) -> str:
    """A Markdown line of the summary as plain text: no bullet, no emphasis, no code marks."""
    s = re.sub(r"^\s*-\s+", "", markdown.strip())
    return s.replace("**", "").replace("`", "")


def capital(s: str) -> str:
    return s[:1].upper() + s[1:]
