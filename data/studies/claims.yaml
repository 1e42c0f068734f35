# The paper's claims, each tested (docs/paper-claims.md), on the audited protocol (issue 25):
# probes scaled by the sheared pressure, a discarded start-up, a fit window of fixed strain.
# Five phi across jamming (0.6104, the paper's chi_s/chi_l state, to 0.7251), both frictions, four rates over 2 decades of inertial number
# (I = 1e-3 ... 1e-1), the unperturbed run and two probe forces at each point (T_eff = D/chi),
# N = 500. The frictional packings are made frictionless and friction is switched on for the
# shear (prepare_friction: "0"), so the frictional states below frictional jamming exist and
# 0.6318 can shear-jam.
# Run: snakemake --profile workflow/profiles/local --configfile data/studies/claims.yaml
study: claims
results: results/claims
build: build-ci
seeds: ["1"]

grid:
  friction: [frictional, frictionless]
  phi: ["0.6104", "0.6318", "0.6428", "0.6623", "0.7251"]   # 0.6104: the paper's chi_s/chi_l point
  # the paper's r; I = 10 r. The first study's r = 3e-5 (strain 0.5) is dropped: with the start-up
  # discarded and a diffusive window it would cost 3x the rest of the grid together (issue 25:
  # drop grid points rather than shorten runs); 3e-4 keeps four rates for Herschel-Bulkley.
  rate: ["1e-4", "3e-4", "1e-3", "1e-2"]
  force: ["0.01", "0.03"]                 # probe forces in units of P_shear d_L^2 (the unperturbed run's P)
  particles: 500
  prepare_friction: "0"
  discard_strain: 1          # the start-up, not measured (the paper averages in the steady state)
  # 1 discarded + 4 (frictionless) or 8 (frictional) measured at every rate, each at least 4 time
  # blocks of twice the longest lag. The frictional MSD grows slower: with the window [0.25, 0.5]
  # 12 of 16 frictional points started it at MSD_z = 0.007-0.0099 d_L^2, short of 0.01 (the
  # audited study of ecd9816), so theirs is [0.5, 1].
  strain: {frictional: 9, frictionless: 5}
  max_lag_strain: {frictional: 1, frictionless: 0.5}   # the MSD fit window [max/2, max] of strain
  samples: 4000
  reference_pressure: 1.0e+7 # [Pa] sets rates and forces of unjammed (P = 0) packings

# the forces of the scan, ISF and relaxation points are scaled by the grid's unperturbed run there
scan:
  points: [{friction: frictional, phi: "0.6623", rate: "1e-3"}, {friction: frictionless, phi: "0.7251", rate: "1e-3"}]
  forces: ["0.003", "0.01", "0.03", "0.1"]
  realisations: 5
  strain: 0.5
  samples: 1000

# chi_z at the grid points comes from the permanent probe, at frictional points too (issue 25 asked
# for the switch-on protocol there, when the frictional probes were scaled by the prepared pressure
# and lost in the noise). Scaled by the sheared pressure they are linear at 39 of 40 runs, and the
# f = 0.03 runs give chi_z to 6-42% (median 26%, the fourth claims run); the 10 switch-on
# realisations of the ISF run at frictional 0.6623 (10 strains of replica MD, about the cost of one
# probe run) gave 0.20 +- 0.17 s/kg, 83%, against 0.48 +- 0.08 (16%) from its f = 0.03 probe run:
# equal precision by switch-on would cost ~27x more. Switch-on stays the cross-check at the ISF
# points (claims.md, "The mobility by two protocols").
isf:
  points: [{friction: frictionless, phi: "0.7251", rate: "1e-3"}, {friction: frictional, phi: "0.6623", rate: "1e-3"}]
  switch_on_force: "0.03"
  isf_force: "0.03"
  realisations: 10
  strain: {frictional: 9, frictionless: 5}   # the grid's discard and lag window (F_s fell only to 0.81 over strain 0.125)
  samples: 4000

# A second damping model: the unperturbed runs at every rate with zeta = 0.05
# instead of the scenes' 0.2, for the T_K exponents' sensitivity to the damping.
damping:
  points: [{friction: frictional, phi: "0.6623"}, {friction: frictionless, phi: "0.7251"}]
  damping_ratio: "0.05"

# The paper's test of "no yield stress": stop the shear and let the packing relax. Frictionless
# 0.6428 ("initially in the solid-like state", the paper says, and unjammed by the shear) against
# the jammed 0.6623, at the slowest rate, sheared past the start-up. Five packings each: whether a
# packing keeps a residual stress is a property of that packing, and the share that keep one is
# the statistic (the third claims run had one: jammed, and that decided nothing about the rest).
relax:
  points: [{friction: frictionless, phi: "0.6428", rate: "1e-4"}, {friction: frictionless, phi: "0.6623", rate: "1e-4"}]
  strain: 2
  samples: 1000
  seeds: ["1", "2", "3", "4", "5"]

emulsion:                    # the default study's ergodicity test (the zeroth-law and Edwards rows)
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  rate: ["1e-4"]
  probe_force: "0.04"
  strain: 1
  samples: 4000
  inherent_every: 20

anneal:
  schedules: {ladder: data/schedules/cooling_ladder.ini, shorter: data/schedules/cooling_ladder_shorter.ini}
compare:
  anneal: [ladder]
  anneal_shorter: [shorter]
  target_strain: 10
  target_seeds: 10
  discard: 0.2
  bootstrap: 2000

report:
  parametric: {friction: frictionless, phi: "0.7251", rate: "1e-3", force: "0.03"}

# Made frictionless (prepare_friction "0"), the frictional packings at 0.6318 and 0.6428 start as
# the frictionless ones do (unjammed or barely jammed), so their steps per strain are the
# frictionless ones (workflow/cost.yaml), not those of the packings jammed with friction on.
cost:
  steps_per_strain_at_I1:
    frictional: {"0.5999": 1000, "0.6104": 1000, "0.6318": 2467, "0.6428": 970, "0.6623": 837, "0.7251": 320}
