"""Where the ``peers`` extra installs: the platforms with a wheel of Blender's ``bpy``.

``bpy==4.2.23`` (the extra's pin) has wheels on PyPI for CPython 3.11 only, on
Linux x86_64 with glibc 2.28 or newer (manylinux_2_28), macOS 11 or newer on arm64
and x86_64, and Windows x86_64; none for Linux on ARM, musl (Alpine) or an older
glibc, nor for another Python. ``make`` asks :func:`main` before installing the
extra; where there is no wheel the study runs without Blender's Decimate, and
``results/tables/rate_distortion.csv`` says so on each of its Blender rows.

``python -m dppla_bench.compression.peers.wheels`` exits 0 where a wheel exists, 1 (and
says why) elsewhere.
"""

from __future__ import annotations

import platform
import sys

#: the extra's pin
BPY = "bpy==4.2.23"
#: the Python of its wheels
PYTHON = (3, 11)


def _version(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(p) for p in text.split(".")[:2])
    except ValueError:
        return ()


def bpy_wheel(system: str | None = None, machine: str | None = None, libc: tuple[str, str] | None = None,
              mac: str | None = None, python: tuple[int, int] | None = None) -> str | None:
    """Why :data:`BPY` has no wheel for a platform, or None where it has one.

    Parameters
    ----------
    system, machine : str, optional
        ``sys.platform`` and ``platform.machine()`` (default: this machine's).
    libc : (str, str), optional
        ``platform.libc_ver()`` on Linux.
    mac : str, optional
        ``platform.mac_ver()[0]`` on macOS.
    python : (int, int), optional
        The Python version.

    Returns
    -------
    str or None

    Examples
    --------
    >>> bpy_wheel("linux", "x86_64", ("glibc", "2.36"), python=(3, 11)) is None
    True
    >>> bpy_wheel("linux", "aarch64", ("glibc", "2.36"), python=(3, 11))
    'bpy==4.2.23 has no wheel for Linux aarch64 (only x86_64 with glibc >= 2.28)'
    """
    system = sys.platform if system is None else system
    machine = (platform.machine() if machine is None else machine).lower()
    python = tuple(sys.version_info[:2]) if python is None else python
    if python != PYTHON:
        return f"{BPY} has wheels for Python 3.11 only (this is {python[0]}.{python[1]})"
    if system.startswith("linux"):
        lib, ver = platform.libc_ver() if libc is None else libc
        if machine != "x86_64":
            return f"{BPY} has no wheel for Linux {machine} (only x86_64 with glibc >= 2.28)"
        if lib != "glibc" or _version(ver) < (2, 28):
            return f"{BPY} needs glibc >= 2.28 on Linux (this libc: {lib or 'unknown'} {ver})".rstrip()
        return None
    if system == "darwin":
        ver = platform.mac_ver()[0] if mac is None else mac
        if machine not in ("arm64", "x86_64") or _version(ver) < (11,):
            return f"{BPY} has wheels for macOS 11 or newer on arm64 and x86_64 (this: {ver} {machine})"
        return None
    if system == "win32":
        return None if machine in ("amd64", "x86_64") else f"{BPY} has no wheel for Windows {machine}"
    return f"{BPY} has no wheel for {system}"


def main() -> int:
    """Exit 0 where :data:`BPY` has a wheel; else 1, saying why on stderr.

    Returns
    -------
    int
    """
    why = bpy_wheel()
    if why:
        print(why, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
