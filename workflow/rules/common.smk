# Helpers of the workflow: the config (command-line values typed, validated, checked)
# and its runs (the study in results/, or each value of a sweep); the input, output and
# params functions the rules use come from dppla_bench.study.pipeline.runs.Runs, the per-gesture
# stages' outputs, inputs and params from dppla_bench.study.pipeline.stages.STAGES.
import os

from snakemake.utils import validate

from dppla_bench.study.pipeline import config as cfgs
from dppla_bench.study.pipeline.runs import Runs

# the schema file completed with the methods' blocks, derived from their specs
SCHEMA = cfgs.load_schema(
    os.path.join(workflow.basedir, "workflow", "schemas", "config.schema.yaml")
)
config.update(cfgs.coerce(dict(config), SCHEMA))
validate(config, schema="../schemas/config.schema.yaml")
cfgs.validate(config, SCHEMA)
cfgs.check_study(config)
RUNS = Runs(config, SCHEMA, rules)


wildcard_constraints:
    **RUNS.constraints(),


param = RUNS.param
stage_inputs = RUNS.stage_inputs
stage_outputs = RUNS.stage_outputs
stage_params = RUNS.stage_params
stage_log = RUNS.stage_log
output_of = RUNS.output_of
gesture_tables = RUNS.gesture_tables
sweep_tables = RUNS.sweep_tables
sweep_columns = RUNS.sweep_columns
sweep_families = RUNS.sweep_families
sweep_rates = RUNS.sweep_rates
sensitivity_files = RUNS.sensitivity_files
sensitivity_values = RUNS.sensitivity_values
sensitivity_recordings = RUNS.sensitivity_recordings
full_only = RUNS.full_only
study_outputs = RUNS.outputs
