# Helpers of the workflow: the config (command-line values typed, then validated once,
# its schema's defaults filled in, and checked across keys) and its runs (the study in
# results/, or each value of a sweep). The rules take their input, output and params
# functions from RUNS (dppla_bench.study.pipeline.runs.Runs), the per-gesture stages'
# outputs, inputs and params from dppla_bench.study.pipeline.stages.STAGES through it.
import os

from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.runs import Runs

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
