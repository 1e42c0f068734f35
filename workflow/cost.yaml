# Measured costs behind the resource requests of workflow/Snakefile (runtime [min], mem_mb);
# read before the study's --configfile, which may override any key. Measured on this project's
# 2 shared cores (README "workflow", "Resource requests").
cost:
  # shear MD per particle and step, the dearest measurement (ISF x8 replicas) of the README's
  # bench/measurement_cost table: frictionless 155, frictional 259 ns
  ns_per_particle_step: {frictionless: 160, frictional: 260}
  # steps per unit strain at I = 1 (steps per strain = this / I), from 1/(rate dt) of 64-sphere
  # packings sheared at I = 1e-2 (unjammed frictionless states: rate from reference_pressure,
  # an upper estimate); 306 for frictional 0.6623 agrees with the README's 3.1e5 at I = 1e-3
  steps_per_strain_at_I1:
    frictional:   {"0.5999": 664, "0.6104": 536, "0.6318": 400, "0.6428": 358, "0.6623": 306, "0.7251": 218}
    frictionless: {"0.5999": 1000, "0.6104": 1000, "0.6318": 2467, "0.6428": 970, "0.6623": 837, "0.7251": 320}
    emulsion: 837            # the 200-particle emulsion at phi = 0.66 (as frictionless 0.6623)
  startup_s: 5               # program start, preparation read, HDF5 output
  prepare_s: 30              # a 1000-sphere preparation incl. expansion (64 spheres: 0.3-6.5 s)
  anneal_s_per_million_steps: 45   # edwards_anneal, N = 200, both cores busy (README: 21-80 s)
  mem_base_mb: 100           # a 64-sphere run peaks at 18 MB resident
  mem_kb_per_particle: 20    # per particle and simulated replica
  safety: 2                  # requested = safety x estimate
  group_below_minutes: 10    # jobs requesting at most this go to group 'short'
