# Measured costs behind the resource requests of workflow/Snakefile (runtime [min], mem_mb);
# read before the study's --configfile, which may override any key. Measured on this project's
# 2 shared cores (docs/workflow.md, "Resource requests").
cost:
  # shear MD per particle and step of the main run (replicas are counted as extra strain below):
  # measured with both cores busy (two shear_md runs side by side, N = 1000, phi = 0.6623, probe
  # force on, after the pair loop's inlining): frictional 132-178 ns, frictionless 57-82 ns (this
  # machine's timings are bimodal from run to run); the upper ends, rounded up
  ns_per_particle_step: {frictionless: 90, frictional: 180}
  # steps per unit strain at I = 1 (steps per strain = this / I), from 1/(rate dt) of 64-sphere
  # packings sheared at I = 1e-2 (unjammed frictionless states: rate from reference_pressure,
  # an upper estimate); 306 for frictional 0.6623 agrees with the 3.1e5 of docs/workflow.md at I = 1e-3
  steps_per_strain_at_I1:
    frictional:   {"0.5999": 664, "0.6104": 536, "0.6318": 400, "0.6428": 358, "0.6623": 306, "0.7251": 218}
    frictionless: {"0.5999": 1000, "0.6104": 1000, "0.6318": 2467, "0.6428": 970, "0.6623": 837, "0.7251": 320}
    emulsion: 837            # the 200-particle emulsion at phi = 0.66 (as frictionless 0.6623)
  startup_s: 5               # program start, preparation read, HDF5 output
  # a 1000-sphere preparation: 16-24 s above phi = 0.6428 (default study); the expanded states
  # take up to 10x longer (64 spheres: 6.5 s at frictional 0.5999 against 0.66 s at 0.6623)
  prepare_s: 240
  # replica_exchange, N = 200, per replica-step with its quenches, both cores busy (default
  # ergodicity study: 282 s hot start, 331 s its 4x shorter twin, with more quenches per step)
  ensemble_s_per_million_replica_steps: 350
  anneal_s_per_million_steps: 45   # edwards_anneal, N = 200, both cores busy (default study: 33 s; docs/edwards_anneal.md: 21-80 s)
  # classification of one leaf's end state (Newton on E, the Hessian of E_J by finite differences
  # of H: dense, ~N^3), N = 200, both cores busy: 9.3 s in the CI study on the local SLURM (6 leaves,
  # 56.6 s for 18000 steps), 7 s in the default study (28 leaves, 428 s for 8.5e6 steps)
  classify_s_per_leaf: 10
  # resident memory: 18 MB peak for 64 spheres, 23 MB for 1000, 26 MB for 1000 with 20 switch-on
  # and 20 ISF replicas (/usr/bin/time); the request is several times that
  mem_base_mb: 100
  mem_kb_per_particle: 2     # per particle and simulated replica
  safety: 2                  # requested = safety x estimate
# Jobs requesting at most this many minutes go to group 'short', which the SLURM profile bundles
# (a top-level key so that --config group_below_minutes=-1 can switch grouping off).
group_below_minutes: 10
