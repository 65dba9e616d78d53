"""Time a whole command and record it: ``python -m dppla_bench.study.pipeline.timed OUT.csv NAME -- CMD ...``.

Used by ``make sweep`` and ``make reproduce``: the wall time of a workflow run
cannot be measured inside it. One row is appended to ``OUT.csv`` per run
(``name, command, cores, seconds, returncode`` and the machine,
:func:`dppla_bench.utils.machine`); the command's exit status is passed on.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

from ...utils import machine, record_row


def main(argv: list[str] | None = None) -> int:
    """Run the command after ``--`` and append its wall time to the CSV.

    Parameters
    ----------
    argv : list of str or None
        ``OUT.csv NAME -- COMMAND ...``; None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        The command's exit status (2 for a bad command line).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--" not in argv or argv.index("--") != 2 or len(argv) < 4:
        print("usage: python -m dppla_bench.study.pipeline.timed OUT.csv NAME -- COMMAND ...", file=sys.stderr)
        return 2
    out, name, cmd = argv[0], argv[1], argv[3:]
    t0 = time.perf_counter()
    rc = subprocess.call(cmd)
    seconds = time.perf_counter() - t0
    record_row(out, {"name": name, "command": " ".join(cmd[1:]), "cores": os.cpu_count(),
                     "seconds": f"{seconds:.1f}", "returncode": rc, **machine()})
    print(f"{name}: {seconds:.1f} s (exit {rc}) -> {out}", file=sys.stderr)
    return rc


if __name__ == "__main__":
    sys.exit(main())
