# SLURM through Snakemake 7's generic cluster mode: one sbatch per job (or per group of short
# jobs), status from status (scontrol/sacct), cancel with scancel. Chosen over 7.21's built-in
# --slurm, whose status polling is clamped to 3 checks per 100 s (docs/workflow.md).
# The rules' resources become the request: runtime [min] -> --time, mem_mb -> --mem, threads -> -c.
# Site settings: the partition below (default-resources), and an account if the site needs one
# (add --account=... to the sbatch line). Export USER if the environment lacks it.
cluster: >-
  mkdir -p .snakemake/slurm-logs &&
  sbatch --parsable --job-name=gt-{rule}
  --partition={resources.slurm_partition} --time={resources.runtime} --mem={resources.mem_mb}
  --cpus-per-task={threads} --output=.snakemake/slurm-logs/{rule}-%j.out
cluster-status: status   # a file of this profile: Snakemake makes the path absolute
cluster-cancel: scancel
jobs: 200                    # jobs in the queue at once
max-status-checks-per-second: 5
latency-wait: 60             # shared-filesystem lag before an output counts as missing
rerun-incomplete: true
keep-going: true
retries: 1                   # a TIMEOUT resubmits once; the run resumes from its checkpoint
# Short jobs (group "short" in the Snakefile: requests <= cost.group_below_minutes) go 16 to an
# sbatch; cores caps what one group asks for (its jobs then run in layers of 2, pitfall: grouped
# resources add up). On a real cluster raise cores to a node's core count.
group-components: [short=16]
cores: 2
default-resources:
  - slurm_partition=debug    # site-specific
  - runtime=60
  - mem_mb=1000
