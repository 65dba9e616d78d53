"""Every compression scheme on the study's rate-distortion gestures: the full exploration.

``python benchmarks/compression.py [--gestures salsa_09 ...] [--skeletons salsa_09 ...]``

Runs :func:`dppla_bench.compression.rate_distortion.rate_distortion` with every scheme of
``SCHEMES`` (the study's config runs only those that matter) on the gestures of the
config's ``rate_distortion`` block (their first seed), built as the study builds them,
and on the whole postures of its ``skeletons``; Blender's settings are the config's.
Rows of the gestures run replace their old rows in ``--out``
(``results/benchmarks/compression.csv``, with a ``seconds`` column per row's scheme
and gesture); ``--summary`` gets :func:`dppla_bench.study.analyses.compression_summary.compression_summary`
of the whole file, and the Markdown lines are printed.
"""

import argparse
import os
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

from dppla_bench.study.analyses.compression_summary import compression_lines, write_compression_summary
from dppla_bench.study.science.gestures import gesture_entries, gesture_from_config
from dppla_bench.compression.rate_distortion import SCHEMES, WHOLE, is_blender, rate_distortion
from dppla_bench.study.pipeline.stages import whole_posture

ROOT = Path(__file__).resolve().parents[1]


def gestures(cfg, names, skeletons):
    """``{label: Gesture}`` of the chosen rate-distortion gestures and whole postures."""
    ents = gesture_entries(synthetic=cfg["synthetic"], recordings=cfg["recordings"])
    chosen = [(g, e) for g, e in ents.items() if e["primary"] and (e["family"] in names or g in names)]
    chosen += [(f"{r}{WHOLE}", whole_posture(ents[r])) for r in skeletons]
    for label, e in chosen:
        path = os.path.join(ROOT, cfg["data_dir"], e["spec"]["file"]) if e["type"] == "recording" else None
        yield label, gesture_from_config(e, cfg, path=path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    ap.add_argument("--gestures", nargs="*", default=None, help="families or ids (default: the config's)")
    ap.add_argument("--skeletons", nargs="*", default=None, help="recordings (default: the config's skeletons)")
    ap.add_argument("--schemes", nargs="+", default=list(SCHEMES), choices=list(SCHEMES))
    ap.add_argument("--skeleton-schemes", nargs="+", default=None, choices=list(SCHEMES),
                    help="the schemes of the whole postures (default: the config's)")
    ap.add_argument("--no-blender", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "results" / "benchmarks" / "compression.csv"))
    ap.add_argument("--summary", default=str(ROOT / "results" / "benchmarks" / "compression_summary.csv"))
    a = ap.parse_args(argv)
    cfg = yaml.safe_load(open(a.config))
    rd = cfg["rate_distortion"]
    names = rd["gestures"] if a.gestures is None else a.gestures
    skeletons = rd.get("skeletons", []) if a.skeletons is None else a.skeletons
    old = pd.read_csv(a.out) if os.path.exists(a.out) else None
    for label, g in gestures(cfg, names, skeletons):
        whole = label.endswith(WHOLE)
        schemes = (a.skeleton_schemes or rd.get("skeleton_schemes") or a.schemes) if whole else a.schemes
        t0 = time.time()
        parts = []
        if not a.no_blender:  # Blender's rows once per gesture (wall seconds: Blender is a subprocess)
            ratios = rd.get("skeleton_blender_ratios", rd["blender_ratios"]) if whole else rd["blender_ratios"]
            parts.append(rate_distortion(g.X, g.fs, gesture=label, shares=rd["shares"], schemes=[],
                                         blender_ratios=ratios, blender_errors=[] if whole else rd["blender_errors_m"]))
            parts[0]["seconds"] = (time.time() - t0) / max(1, len(parts[0]))
        extra = list(parts[0]["stored_floats"]) if parts else []
        for scheme in schemes:  # one scheme at a time: its own CPU seconds
            t1 = time.process_time()
            df = rate_distortion(g.X, g.fs, gesture=label, shares=rd["shares"], schemes=[scheme], blender=False,
                                 budgets=extra)
            df["seconds"] = time.process_time() - t1
            parts.append(df)
        new = pd.concat(parts, ignore_index=True)
        print(f"{label} {g.X.shape}: {time.time() - t0:.0f} s", file=sys.stderr, flush=True)
        if old is not None:
            keep = ~((old["gesture"] == label) & (old["scheme"].isin(new["scheme"].unique())
                                                  | old["scheme"].map(is_blender)
                                                  & (not a.no_blender)))
            old = pd.concat([old[keep], new], ignore_index=True)
        else:
            old = new
        os.makedirs(os.path.dirname(a.out), exist_ok=True)
        old.to_csv(a.out, index=False, float_format="%.6g")
    summary = write_compression_summary(old, a.summary)
    print("\n".join(compression_lines(summary)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
