"""The README's measured numbers are generated, never typed: they match docs/summary.md."""

import pandas as pd

from conftest import ROOT
from dppla_bench import readme, summary


def test_readme_block_is_the_committed_summary():
    text = (ROOT / "README.md").read_text()
    assert summary.check_readme(text, (ROOT / "docs" / "summary.md").read_text()) == []


def test_measured_lines_come_from_the_tables():
    runs = pd.DataFrame({"name": ["reproduce", "sweep noise config/test.yaml", "reproduce"], "command": "x",
                         "cores": 2, "seconds": [700.0, 95.0, 540.0], "returncode": [0, 0, 0]})
    assert readme.run_times(runs) == ["- `make reproduce` (the whole study, 2 cores): 9.0 min wall-clock.",
                                      "- Sweeps: `noise config/test.yaml` 95 s."]
    rd = pd.DataFrame({"gesture": ["g"] * 3, "scheme": ["blender_ratio", "dppla_bezier", "dppla_bezier"],
                       "share": [0.1, 0.05, 0.2], "rmse": [1.0, 0.1, 0.01], "status": "ok"})
    assert "10.0x to 10.0x" in readme.compression(rd)[0]  # Blender's share 0.1: the Bezier within 0.1
