"""``python -m dppla_bench.study.reporting.paper``: the paper outside the workflow.

::

    python -m dppla_bench.study.reporting.paper build [--results results] [--out results/paper.pdf]
        [--config config/config.yaml [config/test.yaml ...]] [--manuscript paper]
    python -m dppla_bench.study.reporting.paper page results/paper.pdf docs/paper-page1.png [--ppi 150]

``build`` reads the config files as the workflow does (merged in order, validated);
``page`` renders one page of a PDF as a PNG (``make readme`` makes the README's image).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from ....errors import DpplaError
from .build import PRINT_PPI, build_paper, first_page_png, load_config


def main(argv: list[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : list of str or None
        The arguments (None: ``sys.argv[1:]``).

    Returns
    -------
    int
        0, or 1 when the paper could not be built (the message on stderr).
    """
    ap = argparse.ArgumentParser(prog="python -m dppla_bench.study.reporting.paper", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="build the PDF from a study's folder")
    b.add_argument("--results", default="results")
    b.add_argument("--out", default=None, help="the PDF (default: RESULTS/paper.pdf)")
    b.add_argument("--config", nargs="+", default=["config/config.yaml"])
    b.add_argument("--schema", default="workflow/schemas/config.schema.yaml")
    b.add_argument("--manuscript", default="paper")
    b.add_argument("--build-dir", default=None)
    p = sub.add_parser("page", help="one page of a PDF as a PNG")
    p.add_argument("pdf")
    p.add_argument("png")
    p.add_argument("--ppi", type=float, default=PRINT_PPI)
    p.add_argument("--page", type=int, default=1)
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        if a.command == "page":
            if not Path(a.pdf).exists():
                print(f"no PDF at {a.pdf} (make paper builds it)", file=sys.stderr)
                return 1
            out = first_page_png(a.pdf, a.png, ppi=a.ppi, page=a.page)
        else:
            conf = load_config(a.config, a.schema)
            out = build_paper(a.results, a.out or Path(a.results) / "paper.pdf", conf, manuscript=a.manuscript,
                              build_dir=a.build_dir, configfiles=a.config)
    except (DpplaError, OSError) as e:
        print(e, file=sys.stderr)
        return 1
    print(f"{out} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
