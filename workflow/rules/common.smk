# Helpers of the workflow: the config (command-line values typed, validated, checked)
# and its runs (the study in results/, or each value of a sweep); the input and params
# functions the rules use come from dppla_bench.study.runs.Runs.
import os

from snakemake.utils import validate

from dppla_bench.study import config as cfgs
from dppla_bench.study.runs import Runs

# the schema file completed with the methods' blocks, derived from their specs
SCHEMA = cfgs.load_schema(
    os.path.join(workflow.basedir, "workflow", "schemas", "config.schema.yaml")
)
config.update(cfgs.coerce(dict(config), SCHEMA))
validate(config, schema="../schemas/config.schema.yaml")
cfgs.validate(config, SCHEMA)
cfgs.check_study(config)
RUNS = Runs(config, SCHEMA)


wildcard_constraints:
    **RUNS.constraints(),


param = RUNS.param
gesture_entry = RUNS.gesture_entry
recording_file = RUNS.recording_file
method_options_of = RUNS.method_options
gesture_file = RUNS.gesture_file
target_files = RUNS.target_files
gesture_tables = RUNS.gesture_tables
sweep_tables = RUNS.sweep_tables
sweep_columns = RUNS.sweep_columns
sweep_families = RUNS.sweep_families
sweep_rates = RUNS.sweep_rates
study_outputs = RUNS.outputs
