# Local runs: every core of this machine (override with -j N); Snakemake 7 profile keys are its
# long options. Resources of the rules (runtime, mem_mb) are ignored here.
cores: all
rerun-incomplete: true       # after a kill: rerun the half-made outputs (the programs resume from checkpoints)
keep-going: true             # independent runs go on when one fails; the exit code says it failed
printshellcmds: false
show-failed-logs: true
