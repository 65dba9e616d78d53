"""The study through a real SLURM cluster with `profiles/slurm`.

Runs where a SLURM cluster answers (`sinfo`), and is skipped, with the reason, elsewhere;
CI starts a one-node cluster on localhost (`.ci/slurm/start.sh`) and sets
DPPLA_REQUIRE_SLURM=1, so that there a missing cluster fails the test instead. The
account is DPPLA_SLURM_ACCOUNT (default `dppla_ci`, any name passes where SLURM has no
accounting), the partition DPPLA_SLURM_PARTITION (default: the cluster's default one).
The command is the README's, `snakemake --profile profiles/slurm` (the workflow profile,
profiles/default, loaded with it); without accounting storage, plus
`--profile profiles/slurm-no-accounting` (job states from squeue).

The tiny study runs once locally and once through SLURM, each timed; the timings per job
(queue wait, run time on the node, delay until Snakemake saw the end) go to
`results/benchmarks/slurm.csv` and `results/benchmarks/slurm_jobs.csv`. With DPPLA_CORPUS=1,
the corpus of tests/test_workflow_corpus.py runs twice more, through the grouped profile
(profiles/slurm-corpus) and inside one allocation (``sbatch --wrap``), each into
`results/benchmarks/corpus.csv`.
"""

import csv
import os
import re
import shutil
import statistics
import subprocess
import time
from datetime import datetime
from pathlib import Path

import pytest
import yaml

from conftest import DATA_DIR, ROOT
from dppla_bench.utils import machine
from workflow_support import (CORPUS, CORPUS_CONFIG, CORPUS_TARGET, SNAKEMAKE, check_corpus, copy_workflow,
                              corpus_copy, record_corpus, run_snakemake, snakemake_command)

# Seconds before the plugin's first status check; it then waits 10 s longer after each
# check that finds no finished job and drops back to this after one that does (plugin
# 2.8). Jobs of the tiny study take 10-20 s on the node, for which 6 s is about best.
STATUS_INIT_S = 6
BENCHMARKS = ROOT / "results" / "benchmarks"
PLACEHOLDERS = {"your_account": "account", "your_partition": "partition"}
TIMESTAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")


def _sh(*cmd, timeout=30):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def cluster():
    """Account, partition and accounting of the SLURM cluster that answers here."""
    reason = None
    if shutil.which("sinfo") is None:
        reason = "no SLURM cluster: sinfo not found"
    else:
        try:
            proc = _sh("sinfo", "-h", "-o", "%P")
        except subprocess.TimeoutExpired:
            reason = "no SLURM cluster answers: sinfo did not answer in 30 s"
        else:
            if proc.returncode != 0:
                last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
                reason = f"no SLURM cluster answers: sinfo failed ({last})"
    if reason:
        if os.environ.get("DPPLA_REQUIRE_SLURM") == "1":
            pytest.fail(f"DPPLA_REQUIRE_SLURM=1 but {reason}")
        pytest.skip(reason)
    partitions = proc.stdout.split()
    default = next((p[:-1] for p in partitions if p.endswith("*")), partitions[0])
    config = _sh("scontrol", "show", "config").stdout
    return {
        "account": os.environ.get("DPPLA_SLURM_ACCOUNT", "dppla_ci"),
        "partition": os.environ.get("DPPLA_SLURM_PARTITION", default),
        "accounting": "accounting_storage/none" not in config,
        "version": _sh("sinfo", "--version").stdout.strip(),
    }


def slurm_copy(dest, cluster, work=None):
    """A copy of the workflow (or ``work``) whose profiles/slurm names this cluster's
    account and partition, edited as a user would: the placeholders replaced, quotes kept."""
    work = copy_workflow(dest) if work is None else work
    path = work / "profiles" / "slurm" / "config.yaml"
    text = path.read_text()
    for placeholder, key in PLACEHOLDERS.items():
        assert f"\"'{placeholder}'\"" in text, f"profiles/slurm lost its {placeholder} placeholder"
        text = text.replace(placeholder, cluster[key])
    path.write_text(text)
    return work


def slurm_command(cluster, *overlays):
    """The README's cluster command: profiles/slurm, the no-accounting profile on top where
    the cluster has no accounting storage, then ``overlays`` (profile names)."""
    cmd = [SNAKEMAKE, "--profile", "profiles/slurm"]
    if not cluster["accounting"]:
        cmd += ["--profile", "profiles/slurm-no-accounting"]
    return cmd + [a for o in overlays for a in ("--profile", f"profiles/{o}")]


def run_slurm(work, cluster, *extra, config=(), overlays=(), timeout=1200):
    """The README's cluster command on the tiny study (``config``: more ``--config``
    entries), with a short first status check and the logs of successful jobs kept."""
    cmd = [*slurm_command(cluster, *overlays), *extra, "--configfile", "config/test.yaml",
           "--slurm-init-seconds-before-status-checks", str(STATUS_INIT_S), "--slurm-keep-successful-logs",
           "--config", f"data_dir={DATA_DIR}", *config]
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=timeout)


def parse_jobs(log):
    """Jobs of a Snakemake log: rule, wildcards, threads, start and end time, SLURM job
    id and log, and whether it failed, by Snakemake job id. The logs of failed jobs that
    Snakemake prints between two rules of "=" (show-failed-logs) are skipped."""
    jobs, ts, block, quoted = {}, None, None, 0
    for line in log.splitlines():
        if line.startswith("Logfile ") and line.endswith(":"):
            quoted = 2  # the rules of "=" still to pass: one opens the log, one closes it
        elif quoted:
            quoted -= bool(re.fullmatch(r"={40,}", line))
        elif m := TIMESTAMP.match(line.strip()):
            ts = datetime.strptime(m[1], "%a %b %d %H:%M:%S %Y")
        elif m := re.match(r"^(?:local)?rule (\w+):$", line):
            block = {"rule": m[1], "wildcards": "", "threads": 1, "start": ts, "failed": False}
        elif re.match(r"^Error in rule \w+:$", line):
            block = "error"
        elif block is not None and (m := re.match(r"^\s+jobid: (\d+)$", line)):
            if block == "error":
                jobs[int(m[1])]["failed"] = True
                block = None
            else:
                jobs[int(m[1])] = block
        elif isinstance(block, dict) and (m := re.match(r"^\s+(wildcards|threads): (.+)$", line)):
            block[m[1]] = int(m[2]) if m[1] == "threads" else m[2]
        elif m := re.match(r"^Finished jobid: (\d+)", line):
            jobs[int(m[1])]["end"] = ts
        elif m := re.match(r"^Job (\d+) has been submitted with SLURM jobid (\d+) \(log: (.+)\)\.$", line):
            jobs[int(m[1])].update(slurm_jobid=m[2], slurm_log=m[3])
    return jobs


def scontrol_jobs(ids):
    """`scontrol show job` of the given SLURM job ids (finished jobs stay visible for
    the cluster's MinJobAge), as key=value dicts."""
    out = _sh("scontrol", "-o", "show", "job").stdout
    jobs = {}
    for line in out.splitlines():
        fields = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
        if fields.get("JobId") in ids:
            jobs[fields["JobId"]] = fields
    return jobs


def minutes(limit):
    """SLURM's [D-]HH:MM:SS as minutes."""
    days, _, hms = limit.rpartition("-")
    h, m, s = (int(x) for x in hms.split(":"))
    return int(days or 0) * 1440 + h * 60 + m + s / 60


def megabytes(mem):
    return float(mem[:-1]) * {"M": 1, "G": 1024, "T": 1024**2}[mem[-1]]


def when(stamp):
    return datetime.fromisoformat(stamp)


def tables(work):
    """Every CSV under results/tables but the run times (*timings*), which differ run to run."""
    root = work / "results" / "tables"
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*.csv"))
            if "timings" not in p.name}


def profile(name):
    return yaml.safe_load((ROOT / "profiles" / name / "config.yaml").read_text())


def test_no_cluster_profile_sets_a_key_of_the_workflow_profile():
    """Snakemake loads profiles/default (the workflow profile) with every --profile, and
    a top-level key in both is the workflow profile's alone: a cluster profile sharing
    one (default-resources, set-resources) would lose its values, account included."""
    workflow = set(profile("default"))
    assert {"set-resources", "cores"} <= workflow and "default-resources" not in workflow
    clusters = sorted(p.name for p in (ROOT / "profiles").iterdir() if p.name != "default")
    assert {"slurm", "slurm-no-accounting", "slurm-corpus", "cluster-local"} <= set(clusters)
    for name in clusters:
        assert not set(profile(name)) & workflow, name
    assert set(profile("slurm")["default-resources"]) >= {"slurm_account", "slurm_partition"}


def test_account_partition_and_rule_resources_reach_snakemake_as_written(tmp_path):
    """The README's command: the account and partition of profiles/slurm and the per-rule
    resources of profiles/default both reach every job. Resource strings of a profile are
    Python expressions: with the inner quotes the profile keeps, 2024-1 stays 2024-1 (not
    2023) and input stays input."""
    work = slurm_copy(tmp_path, {"account": "2024-1", "partition": "input"})
    proc = subprocess.run([SNAKEMAKE, "-n", "--profile", "profiles/slurm", "--configfile", "config/test.yaml",
                           "--config", f"data_dir={DATA_DIR}"], cwd=work, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = proc.stdout + proc.stderr
    assert "profiles/slurm and workflow specific profile profiles/default for setting" in out
    lines = [line for line in out.splitlines() if line.strip().startswith("resources:")]
    assert len(lines) >= 10
    for line in lines:
        assert "slurm_account=2024-1," in line and "slurm_partition=input," in line, line
    assert sum("mem_mb=1500," in line and "cpus_per_task=2" in line for line in lines) == 3  # select_targets


@pytest.fixture(scope="module")
def study(cluster, tmp_path_factory):
    """The tiny study run locally and through SLURM, timed, with the SLURM jobs."""
    local = copy_workflow(tmp_path_factory.mktemp("local"))
    t0 = time.perf_counter()
    local_proc = run_snakemake(local)
    local_wall = time.perf_counter() - t0
    work = slurm_copy(tmp_path_factory.mktemp("slurm"), cluster)
    t0 = time.perf_counter()
    proc = run_slurm(work, cluster)
    slurm_wall = time.perf_counter() - t0
    assert proc.returncode == 0, f"the study failed through SLURM:\n{proc.stderr[-5000:]}"
    jobs = parse_jobs(proc.stderr)
    submitted = {j["slurm_jobid"] for j in jobs.values() if "slurm_jobid" in j}
    run = {"local": local, "work": work, "jobs": jobs, "local_jobs": parse_jobs(local_proc.stderr),
           "scontrol": scontrol_jobs(submitted), "local_wall": local_wall, "slurm_wall": slurm_wall}
    write_timings(run, cluster)
    return run


def write_timings(run, cluster):
    """results/benchmarks/slurm_jobs.csv (one row per SLURM job) and slurm.csv (summary)."""
    local_s = {(j["rule"], j["wildcards"]): (j["end"] - j["start"]).total_seconds()
               for j in run["local_jobs"].values() if "end" in j}
    rows = []
    for job in run["jobs"].values():
        info = run["scontrol"].get(job.get("slurm_jobid"))
        if info is None:
            continue
        submit, start, end = (when(info[k]) for k in ("SubmitTime", "StartTime", "EndTime"))
        turnaround = (job["end"] - job["start"]).total_seconds()
        here = local_s[(job["rule"], job["wildcards"])]
        rows.append({"rule": job["rule"], "wildcards": job["wildcards"], "slurm_jobid": info["JobId"],
                     "cpus": int(info["NumCPUs"]), "local_s": here,
                     "queue_s": (start - submit).total_seconds(), "run_s": (end - start).total_seconds(),
                     "seen_s": (job["end"] - end).total_seconds(), "turnaround_s": turnaround,
                     "overhead_s": turnaround - here})
    BENCHMARKS.mkdir(parents=True, exist_ok=True)
    with open(BENCHMARKS / "slurm_jobs.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)

    def median(key):
        return statistics.median(r[key] for r in rows)

    summary = [
        ("local_wall_s", run["local_wall"], "tiny study, snakemake --cores all (2 cores)"),
        ("slurm_wall_s", run["slurm_wall"], "tiny study, --profile profiles/slurm, one node"),
        ("slurm_over_local", run["slurm_wall"] / run["local_wall"], "ratio of wall times"),
        ("slurm_jobs", len(rows), "jobs submitted with sbatch"),
        ("median_local_job_s", median("local_s"), "a job's time in the local run"),
        ("median_queue_s", median("queue_s"), "sbatch to start on the node"),
        ("median_run_extra_s", statistics.median(r["run_s"] - r["local_s"] for r in rows),
         "run on the node minus the local run (Snakemake start-up in the job, srun)"),
        ("median_seen_s", median("seen_s"), "end on the node to Snakemake seeing it (status polling)"),
        ("median_overhead_s", median("overhead_s"), "per job: submission to seen, minus the local run"),
        ("median_overhead_free_node_s", statistics.median(r["run_s"] - r["local_s"] + r["seen_s"] for r in rows),
         "the same without the wait for a free CPU: start-up in the job plus polling"),
        ("mean_overhead_s", statistics.mean(r["overhead_s"] for r in rows), ""),
        ("status_init_s", STATUS_INIT_S, "--slurm-init-seconds-before-status-checks"),
    ]
    with open(BENCHMARKS / "slurm.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["metric", "value", "note"])
        writer.writerows((k, round(v, 2), note) for k, v, note in summary)
        status = "sacct" if cluster["accounting"] else "squeue"
        writer.writerow(("cluster", cluster["version"], f"status command {status}"))
        writer.writerows((k, v, "where it ran") for k, v in machine().items())


@pytest.mark.slow
def test_slurm_run_gives_byte_identical_tables(study):
    local, slurm = tables(study["local"]), tables(study["work"])
    assert len(local) >= 2, sorted(local)
    assert sorted(slurm) == sorted(local)
    different = [name for name in local if slurm[name] != local[name]]
    assert not different, f"tables differ between SLURM and local: {different}"


@pytest.mark.slow
def test_sbatch_gets_the_account_partition_and_resources_of_the_profile(study, cluster):
    cluster_profile = yaml.safe_load((study["work"] / "profiles" / "slurm" / "config.yaml").read_text())
    default, per_rule = cluster_profile["default-resources"], profile("default")["set-resources"]
    jobs = [j for j in study["jobs"].values() if "slurm_jobid" in j]
    assert len(jobs) >= 10 and all("end" in j for j in jobs)
    missing = {j["slurm_jobid"] for j in jobs} - set(study["scontrol"])
    assert not missing, f"scontrol no longer shows jobs {missing} (MinJobAge too short?)"
    for job in jobs:
        got = study["scontrol"][job["slurm_jobid"]]
        want = {**default, **per_rule.get(job["rule"], {})}
        cpus = want.get("cpus_per_task", job["threads"])
        name = f"{job['rule']} {job['wildcards']}"
        assert got["Account"].lower() == cluster["account"].lower(), name
        assert got["Partition"] == cluster["partition"], name
        assert megabytes(got["MinMemoryNode"]) == want["mem_mb"], name
        assert minutes(got["TimeLimit"]) == want["runtime"], name
        assert int(got["CPUs/Task"]) == cpus, name
    assert any(int(study["scontrol"][j["slurm_jobid"]]["CPUs/Task"]) > 1 for j in jobs)


@pytest.mark.slow
def test_a_job_failing_on_the_node_is_reported_with_its_slurm_log(cluster, tmp_path):
    """A recording with a wrong marker: its job fails on the node, Snakemake names the
    job's SLURM log, and under --keep-going the other gesture jobs finish."""
    work = slurm_copy(tmp_path, cluster)
    path = work / "config" / "test_recordings.tsv"
    rows = path.read_text().splitlines()
    bad = rows[-1].replace("shoulder_abduction", "wrong_marker", 1).replace("\tcentusrs\t", "\tno_such_marker\t")
    path.write_text("\n".join(rows + [bad]) + "\n")
    proc = run_slurm(work, cluster, "--keep-going", "--until", "make_gesture")
    assert proc.returncode != 0
    jobs = parse_jobs(proc.stderr)
    failed = [j for j in jobs.values() if j["failed"]]
    assert [j["wildcards"] for j in failed] == ["study=results, gesture=wrong_marker"], proc.stderr[-3000:]
    slurm_log = Path(failed[0]["slurm_log"])
    assert slurm_log.is_file() and str(slurm_log) in proc.stderr.split("Error in rule")[1]
    assert "Error in rule" in slurm_log.read_text()
    assert "no_such_marker" in proc.stderr  # the reason, from the job's log (show-failed-logs)
    others = [j for j in jobs.values() if not j["failed"] and "slurm_jobid" in j]
    assert len(others) >= 2 and all("end" in j for j in others), proc.stderr[-3000:]


@pytest.mark.slow
@CORPUS
def test_a_corpus_runs_through_slurm_in_grouped_jobs(cluster, tmp_path):
    """The corpus of tests/test_workflow_corpus.py through the cluster profile and
    profiles/slurm-corpus: the jobs of 25 recordings per SLURM job, the same tables."""
    work, names = corpus_copy(tmp_path)
    slurm_copy(tmp_path, cluster, work)
    t0 = time.perf_counter()
    proc = run_slurm(work, cluster, CORPUS_TARGET, config=CORPUS_CONFIG, overlays=("slurm-corpus",), timeout=3600)
    seconds = time.perf_counter() - t0
    assert proc.returncode == 0, f"the corpus failed through SLURM:\n{proc.stderr[-5000:]}"
    check_corpus(work, names)
    submitted = re.findall(r"has been submitted with SLURM jobid (\d+)", proc.stderr)
    assert len(submitted) <= -(-len(names) // 25) + 1, len(submitted)  # the groups, and the corpus tables
    record_corpus("through SLURM, --profile profiles/slurm --profile profiles/slurm-corpus, one node", names,
                  seconds, "DPPLA_CORPUS=1 pytest -m slow tests/test_workflow_slurm.py")


@pytest.mark.slow
@CORPUS
def test_a_corpus_runs_inside_one_allocation(cluster, tmp_path):
    """The same corpus as one SLURM job on a whole node: the README's ``sbatch --wrap``
    command, Snakemake run locally inside the allocation (no job of its own submitted),
    the same tables; its recordings per minute beside the grouped run's."""
    work, names = corpus_copy(tmp_path)
    node = _sh("sinfo", "-h", "-N", "-p", cluster["partition"], "-o", "%c %m").stdout.split()
    cpus, mem_mb = int(node[0]), int(node[1])
    inner = " ".join(snakemake_command(CORPUS_TARGET, config=CORPUS_CONFIG))
    cmd = ["sbatch", "--wait", f"--account={cluster['account']}", f"--partition={cluster['partition']}",
           "--nodes=1", f"--cpus-per-task={cpus}", f"--mem={mem_mb}", "--time=60",
           "--output=corpus-%j.log", f"--wrap={inner}"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=3600)
    seconds = time.perf_counter() - t0
    logs = sorted(work.glob("corpus-*.log"))
    assert proc.returncode == 0, (proc.stderr + "".join(p.read_text()[-5000:] for p in logs))[-5000:]
    assert len(logs) == 1 and "submitted with SLURM jobid" not in logs[0].read_text()
    check_corpus(work, names)
    record_corpus(f"through SLURM, snakemake --cores all inside one sbatch allocation ({cpus} CPUs), one node",
                  names, seconds, "DPPLA_CORPUS=1 pytest -m slow tests/test_workflow_slurm.py")
