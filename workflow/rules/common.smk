# Helpers of the workflow: the config (command-line values typed, then validated once,
# its schema's defaults filled in, and checked across keys) and its runs (the study in
# results/, or each value of a sweep). The rules take their input, output and params
# functions from RUNS (dppla_bench.study.pipeline.runs.Runs), the per-gesture stages'
# outputs, inputs and params from dppla_bench.study.pipeline.stages.STAGES through it.
import os

from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.runs import Runs
from dppla_bench.study.reporting import figure_files

# the schema file completed with the methods' blocks, derived from their specs
SCHEMA = cfgs.load_schema(
    os.path.join(workflow.basedir, "workflow", "schemas", "config.schema.yaml")
)
config.update(cfgs.coerce(dict(config), SCHEMA))
cfgs.validate(config, SCHEMA)
cfgs.check_study(config)
RUNS = Runs(config, SCHEMA, rules)


wildcard_constraints:
    **RUNS.constraints(),


def figure_outputs(rule):
    """A figure rule's outputs, from the figure files' registry
    (dppla_bench.study.reporting.figure_files): each figure's PNG, in the report with its
    caption and place, and its SVG beside it as ``<name>_svg``."""
    out = {}
    for f in figure_files.of_rule(rule):
        png = f"{{study}}/{f.path}.png"
        if f.caption is not None:
            labels = (
                {"gesture": "{gesture}", "figure": f.name} if f.per_gesture else None
            )
            png = report(
                png,
                caption=f"../report/{f.caption}",
                category=f.category,
                subcategory=f.subcategory,
                labels=labels,
            )
        out[f.name] = png
        out[f"{f.name}_svg"] = f"{{study}}/{f.path}.svg"
    return out
