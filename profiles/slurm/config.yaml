# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, installed with the `pipeline`
# extra). Use:   snakemake --profile profiles/slurm
# Each key is the long command-line option without its dashes (`jobs: 40` is `--jobs 40`).
# Dry-run anywhere, no SLURM needed:   snakemake -n --profile profiles/slurm
# (the plugin only calls sbatch/sacct when a job is submitted; tests/test_pipeline.py checks the dry run).
executor: slurm
# at most this many jobs queued or running at once (16 simulate_case jobs exist in the full DAG)
jobs: 40
# resources of every job unless a rule sets its own; runtime in minutes, memory in MB.
# simulate_case (<= 20 runs of one case, one core, < 0.5 GB) takes about 1 min; the rest take seconds.
# Set your cluster's partition and account here or on the command line, e.g.
#   --default-resources slurm_partition=short slurm_account=myproject
default-resources:
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_partition: "short"
  # slurm_account: "myproject"
# rules listed as `localrules` in the Snakefile (all, collect_catalog, make_tables) run on the submit host.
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
