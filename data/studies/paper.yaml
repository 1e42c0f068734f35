# The paper's whole study (Potiguar & Makse): six phi x nine rates x frictional/frictionless,
# each with an unperturbed run and five probe forces; a linear-response scan at every grid point;
# ISF runs at every phi and friction at r = 1e-4; the 200-particle emulsion at all nine rates
# with the ergodicity test at each; the annealing tree (paper.ini) and the T* ladder.
# Core-hours: docs/workflow.md (snakemake -n with this file lists every job and its request).
# Run: snakemake --profile workflow/profiles/slurm --configfile data/studies/paper.yaml
study: paper
results: results/paper
build: build-ci
seeds: ["1"]

grid:
  friction: [frictional, frictionless]
  phi: ["0.5999", "0.6104", "0.6318", "0.6428", "0.6623", "0.7251"]
  rate: ["1e-6", "5e-6", "1e-5", "5e-5", "1e-4", "5e-4", "1e-3", "5e-3", "1e-2"]   # I = 10 r
  force: ["0.003", "0.01", "0.03", "0.1", "0.3"]      # units of P d_L^2
  particles: null            # N = 1000
  # strain per rate: 3 where it is cheap, less at the slowest rates (hours per run)
  strain: {"1e-6": 0.5, "5e-6": 1, "1e-5": 1, "5e-5": 2, "1e-4": 3, "5e-4": 3, "1e-3": 3, "5e-3": 3, "1e-2": 3}
  samples: 4000
  reference_pressure: 1.0e+7 # [Pa] rates and forces of the unjammed frictionless states

scan:
  points: grid
  forces: ["0.003", "0.01", "0.03", "0.1", "0.3"]
  realisations: 5
  strain: {"1e-6": 0.1, "5e-6": 0.2, "1e-5": 0.2, "5e-5": 0.5, "1e-4": 0.5, "5e-4": 0.5, "1e-3": 0.5, "5e-3": 0.5, "1e-2": 0.5}
  samples: 2000

isf:
  points:
    - {friction: frictional, phi: "0.5999", rate: "1e-4"}
    - {friction: frictional, phi: "0.6104", rate: "1e-4"}
    - {friction: frictional, phi: "0.6318", rate: "1e-4"}
    - {friction: frictional, phi: "0.6428", rate: "1e-4"}
    - {friction: frictional, phi: "0.6623", rate: "1e-4"}
    - {friction: frictional, phi: "0.7251", rate: "1e-4"}
    - {friction: frictionless, phi: "0.5999", rate: "1e-4"}
    - {friction: frictionless, phi: "0.6104", rate: "1e-4"}
    - {friction: frictionless, phi: "0.6318", rate: "1e-4"}
    - {friction: frictionless, phi: "0.6428", rate: "1e-4"}
    - {friction: frictionless, phi: "0.6623", rate: "1e-4"}
    - {friction: frictionless, phi: "0.7251", rate: "1e-4"}
  switch_on_force: "0.03"
  isf_force: "0.03"
  realisations: 20
  strain: 3
  samples: 4000

emulsion:
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  rate: ["1e-6", "5e-6", "1e-5", "5e-5", "1e-4", "5e-4", "1e-3", "5e-3", "1e-2"]
  probe_force: "0.04"
  strain: 3
  samples: 4000
  inherent_every: 20

anneal:
  # the annealing tree and the cooling ladder of data/studies/ergodicity_paper.yaml with its 4x shorter twin
  # (data/schedules/); re-point by editing these paths
  schedules: {tree: data/schedules/paper.ini, ladder: data/schedules/cooling_ladder_paper.ini,
              shorter: data/schedules/cooling_ladder_paper_shorter.ini}
compare:
  anneal: [ladder]           # E_final(T*) from the ladder's leaves
  anneal_shorter: [shorter]
  target_strain: 10
  target_seeds: 10
  discard: 0.2
  bootstrap: 2000

report:
  parametric: {friction: frictional, phi: "0.6623", rate: "1e-4", force: "0.03"}
