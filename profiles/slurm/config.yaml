# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm 2.8, installed with the `pipeline` extra),
# for clusters with and without job accounting (slurmdbd). Run from the repository's root on a login node, in a
# folder every compute node sees (a shared file system), with this project's .venv installed there:
#   SBATCH_PARTITION=short .venv/bin/snakemake --profile profiles/slurm
# Each key is Snakemake's long command-line option without its dashes (`jobs: 50` is `--jobs 50`); an option on
# the command line replaces the profile's value (for default-resources and set-resources: the whole list, so
# set the partition and the account with SBATCH_PARTITION / SBATCH_ACCOUNT, below, not --default-resources).
# Dry-run anywhere, no SLURM needed: snakemake -n --profile profiles/slurm (tests/test_pipeline.py checks it);
# `make test-slurm` runs the tiny DAG through this profile on a real single-node SLURM without accounting
# (tests/slurm/test_slurm_dag.py). README, "Running on a cluster": what to set, watching jobs, resuming.

# the profile is a YTE template (Snakemake's YAML templating): the ?-expressions below read the environment
__use_yte__: true
__definitions__:
  - import os

executor: slurm
# at most this many jobs queued or running at once. The full DAG (`snakemake -n --profile profiles/slurm`,
# workflow/pipeline.yaml) has 70 jobs: 41 simulate_case (3 presets x 9 cases, 5 transit, 3 control and 6 planar
# cases), 8 jobs of the local rules (below) and 21 others, so 62 go to SLURM. 48 are ready at the start: the 41
# simulations and the 7 jobs that read no run (sensitivity, printed variant, printed explanations, climber
# balance, design figures, control locus, planar modes); 50 queues all of them at once.
jobs: 50

# Resources of every job unless set-resources (below) sets the rule's own; runtime in minutes (sbatch -t), memory
# in MB (--mem), cpus_per_task (-c): every job is one Python process on one core.
# Measured 2026-12-14 on this project's 2-core machine ("vm", 24 GB): a full `snakemake -j2` from clean with cold
# numba caches, 12 min 54 s because another engineer's one-core job ran beside it throughout (quiet: 364 s, `make
# bench`), so the times are about twice the quiet ones; per job the wall time (.snakemake/metadata) and the peak
# resident memory of its process tree (sampled from /proc). Every job but those in set-resources took <= 27 s and
# <= 390 MiB: plot_figures 24-27 s, 386 MiB; plot_control 16 s, 347 MiB; compute_convergence, plot_convergence,
# compute_control_locus 5-15 s; the rest <= 12 s. The defaults leave at least 20x the time and 2.5x the memory.
default-resources:
  runtime: 10
  mem_mb: 1000
  cpus_per_task: 1
  # the partition and the account from the environment, when set (sbatch's own variables; the executor
  # otherwise picks the cluster's default partition, `sinfo`'s `*`, and guesses an account, see slurm-* below):
  #   SBATCH_PARTITION=short SBATCH_ACCOUNT=myproject .venv/bin/snakemake --profile profiles/slurm
  # With accounting the executor checks a given account against your associations (sacctmgr, else sshare) and
  # stops if it is not yours; without accounting none is needed (a given one is passed on unchecked, with the
  # warning "Both 'sacctmgr' and 'sshare' returned empty results ... Proceeding without account validation").
  ?if os.environ.get("SBATCH_PARTITION"):
    slurm_partition: ?os.environ["SBATCH_PARTITION"]
  ?if os.environ.get("SBATCH_ACCOUNT"):
    slurm_account: ?os.environ["SBATCH_ACCOUNT"]

# The heavy rules' own runtime and memory (same measurement), at least 10x the time and 2.5x the memory; a value is
# a Python expression of the job's `wildcards` and `attempt` (1, then 2 on the retry below: a job killed for its
# time or memory is resubmitted with twice both). simulate_case by case: control_offset 132 s, 448 MiB;
# planar_convergence 121 s, 439 MiB; planar_transit_time 74 s, 360 MiB; transit_mass 67 s, 331 MiB;
# control_transit 63 s, 364 MiB; transit_departure 60 s, 332 MiB; convergence_fem 50-56 s (each preset), 316 MiB;
# control_counterweight 47 s, 304 MiB; planar_pair 42 s, 317 MiB; the 30 other jobs 3-27 s, <= 361 MiB (default-
# resources). compute_printed_explanations 62 s, 318 MiB; compute_printed_variant 51 s, 135 MiB.
set-resources:
  simulate_case:
    runtime: >-
      (30 if wildcards.case in ('control_offset', 'planar_convergence', 'planar_transit_time', 'transit_mass',
      'control_transit', 'transit_departure', 'convergence_fem', 'control_counterweight', 'planar_pair') else 10)
      * attempt
    mem_mb: >-
      (2000 if wildcards.case in ('control_offset', 'planar_convergence', 'planar_transit_time', 'control_transit')
      else 1000) * attempt
  compute_printed_explanations:
    runtime: "30 * attempt"
    mem_mb: "1500 * attempt"
  compute_printed_variant:
    runtime: "30 * attempt"
    mem_mb: "1000 * attempt"

# The rules listed as `localrules` in rules/common.smk (all, extract_metrics, extract_convergence_metrics,
# extract_study_metrics, collect_catalog, make_tables: 8 jobs of the full DAG, 17-26 s for each metric extraction,
# the others <= 5 s) run on the login node, started by this Snakemake, not by SLURM.
# A shared file system may show a job's new files late: wait this long (s) for them before declaring it failed.
latency-wait: 60
# a job that failed (a node failure, its time or memory limit) is resubmitted once, with attempt = 2
retries: 1
# resume after a failure (of a job, of the cluster, of this Snakemake process): the same command redoes the jobs
# a killed run left incomplete instead of stopping with IncompleteFilesException
rerun-incomplete: true
# keep going with independent jobs when one fails; print shell commands and, for a failed job, its logs
keep-going: true
printshellcmds: true
show-failed-logs: true

# --- the SLURM executor's own options (`snakemake --help`, section slurm) ---
# Job states from squeue, not sacct: works with and without accounting (without it, sacct knows no job and the
# default, sacct whenever it is installed, waits forever for the first job). squeue shows a finished job for
# MinJobAge seconds (`scontrol show config | grep MinJobAge`, default 300), which must be longer than the longest
# wait between two status checks (180 s); when MinJobAge is shorter than 3x slurm-init-seconds-before-status-checks
# (60 s here) and sacct is installed, the executor uses sacct by itself. On a cluster with accounting you may
# prefer sacct (the plugin's choice for many jobs; needed for --slurm-efficiency-report): --slurm-status-command
# sacct.
slurm-status-command: squeue
# The first status check 20 s after a submission, and again 20 s after a check that saw a job end (+10 s after each
# check that saw none, up to 180 s); the plugin's 40 s more than doubles the turnaround of this DAG's jobs (most
# take seconds, the longest 2 min), and the query (one squeue for all jobs of the run) costs the cluster little.
slurm-init-seconds-before-status-checks: 20
# No account given (SBATCH_ACCOUNT unset): the executor tries to guess one with sacct, which fails in plugin 2.8 on
# every cluster (it hands `| tail -1` to sacct as arguments: "sacct: invalid option -- '1'"), warns "No SLURM
# account given, trying to guess" and "Unable to guess SLURM account. Trying to proceed without." and submits
# without -A: sbatch then uses your default account (with accounting) or none (without). Harmless; where a job
# needs another account, set SBATCH_ACCOUNT. --slurm-no-account would not silence it (plugin 2.8 defines the
# option and never reads it), so it is not set here.
# The per-job SLURM logs (sbatch --output): logs/slurm/rule_<rule>/<wildcards>/<jobid>.log under the working
# directory, git-ignored like the rules' own logs in logs/<rule>/. The executor deletes a successful job's log
# when it ends (--slurm-keep-successful-logs keeps them) and, at the end of a run, every log older than 10 days
# (--slurm-delete-logfiles-older-than); a failed job's log is kept and shown (show-failed-logs).
slurm-logdir: logs/slurm
