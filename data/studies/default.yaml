# The default study (minutes on 2 cores): the paper's N = 1000 packings at the two densest phi,
# frictional and frictionless, four of the paper's fastest rates, the unperturbed run and two
# probe forces at each, one linear-response scan, one ISF run, and the paper's method of the
# ergodicity test (the 200-particle emulsion, its Makse-Kurchan T* ladder, compare). The test on
# the inherent-structure ensemble is its own study: data/studies/ergodicity.yaml (scripts/run-study).
# Run: snakemake --profile workflow/profiles/local --configfile data/studies/default.yaml
# Quote every sweep value: they become paths (YAML 0.50 would be the path phi0.5).
study: default
results: results/default
build: build-ci
seeds: ["1"]

grid:
  friction: [frictional, frictionless]
  phi: ["0.6623", "0.7251"]
  rate: ["1e-2", "5e-3", "1e-3", "5e-4"]   # the paper's r; I = 10 r
  force: ["0.01", "0.03"]    # probe forces in units of P d_L^2 (the linear range of the scans in docs/validation.md)
  particles: null            # the scenes' N = 1000
  strain: 1
  samples: 1000
  reference_pressure: 1.0e+7 # [Pa] sets rates and forces of unjammed (P = 0) packings

scan:
  points: [{friction: frictional, phi: "0.6623", rate: "1e-3"}]
  forces: ["0.003", "0.01", "0.03", "0.1", "0.3"]
  realisations: 5
  strain: 0.5
  samples: 1000

isf:
  points: [{friction: frictionless, phi: "0.7251", rate: "1e-3"}]
  switch_on_force: "0.1"
  isf_force: "0.03"
  realisations: 10
  strain: 1
  samples: 1000

emulsion:                    # the system of data/studies/ergodicity.yaml
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  rate: ["1e-4"]             # I = 1e-3
  probe_force: "0.04"        # 0.01 N at P = 2.5e7 Pa
  strain: 1
  samples: 4000
  inherent_every: 20         # quenches to the inherent structures, the compare control

anneal:
  # the cooling ladder of data/studies/ergodicity.yaml and its 4x shorter twin (tools/cooling_ladder.sh)
  schedules: {ladder: data/schedules/cooling_ladder.ini, shorter: data/schedules/cooling_ladder_shorter.ini}
compare:
  anneal: [ladder]
  anneal_shorter: [shorter]  # the convergence check in annealing length
  target_strain: 10          # error bars extrapolated to the paper-length study
  target_seeds: 10
  discard: 0.2
  bootstrap: 2000

report:
  parametric: {friction: frictional, phi: "0.6623", rate: "1e-3", force: "0.03"}
