# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, installed with the `pipeline`
# extra). Use:   snakemake --profile profiles/slurm
# Each key is the long command-line option without its dashes (`jobs: 40` is `--jobs 40`).
# Dry-run anywhere, no SLURM needed:   snakemake -n --profile profiles/slurm
# (the plugin only calls sbatch/sacct when a job is submitted; tests/test_pipeline.py checks the dry run).
executor: slurm
# at most this many jobs queued or running at once. The full DAG (`snakemake -n --profile profiles/slurm`,
# workflow/pipeline.yaml) has 62 jobs: 35 simulate_case (3 presets x 9 cases, 5 transit and 3 control cases),
# 8 jobs of local rules (below) and 19 others, so 54 go to SLURM. 41 are ready at the start: the 35
# simulations and the 6 jobs that read no run (sensitivity, printed variant and explanations, climber balance,
# design figures, control locus).
jobs: 40
# resources of every job unless a rule sets its own; runtime in minutes, memory in MB.
# simulate_case (<= 20 runs of one case, one core, < 0.5 GB) took 3-62 s a job on this project's 2-core machine
# (.snakemake/metadata of a full run, 2026-12-13), compute_printed_explanations 48 s, the rest under 30 s.
# Set your cluster's partition and account here or on the command line, e.g.
#   --default-resources slurm_partition=short slurm_account=myproject
default-resources:
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_partition: "short"
  # slurm_account: "myproject"
# rules listed as `localrules` in rules/common.smk (all, extract_metrics, extract_convergence_metrics,
# extract_study_metrics, collect_catalog, make_tables: 8 jobs of the full DAG) run on the submit host.
# SLURM's shared file system may show new files late: wait for them before declaring a job failed.
latency-wait: 60
# a simulation killed by a node failure is resubmitted once
retries: 1
# keep going with independent jobs when one fails; print shell commands and failure reasons
keep-going: true
printshellcmds: true
show-failed-logs: true
# the per-job SLURM logs go under logs/ (git-ignored), beside the rules' own logs
slurm-logdir: logs/slurm
