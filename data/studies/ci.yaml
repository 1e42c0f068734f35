# The CI study (seconds): every rule of workflow/Snakefile once or a few times, on 64-sphere
# versions of the paper's phi = 0.6623 packings, four rates, one probe force, a 4-path T* ladder.
# Run: snakemake --profile workflow/profiles/local --configfile data/studies/ci.yaml
# Quote every sweep value: they become paths (YAML 0.50 would be the path phi0.5).
study: ci
results: results/ci
build: build-ci
seeds: ["1"]

grid:                        # the D_z, chi_z, T_eff, T_K, stress figures
  friction: [frictional, frictionless]
  phi: ["0.6623"]
  rate: ["1e-2", "5e-3", "1e-3", "5e-4"]   # the paper's r; I = 10 r
  force: ["0.03"]            # probe forces in units of P d_L^2 (P of the sheared unperturbed run)
  particles: 64              # null: the scenes' N = 1000
  strain: 0.5                # or a map rate -> strain
  discard_strain: 0.1        # the start-up, not measured (measure.discard-strain)
  max_lag_strain: 0.025      # the longest MSD lag as a strain (run-point lagstrain:)
  samples: 400
  reference_pressure: 1.0e+7 # [Pa] sets rates and forces of unjammed (P = 0) packings

scan:                        # linear-response scans (AD/f collapse)
  points: [{friction: frictionless, phi: "0.6623", rate: "1e-2"}]   # or: grid
  forces: ["0.003", "0.01", "0.03", "0.1"]
  realisations: 4
  strain: 0.5
  samples: 400

isf:                         # ISF route against the Einstein (switch-on) T_eff
  points: [{friction: frictionless, phi: "0.6623", rate: "1e-2"}]
  switch_on_force: "0.03"
  isf_force: "0.03"
  realisations: 4
  strain: 0.5
  samples: 400

emulsion:                    # the 200-particle emulsion of the ergodicity test
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  rate: ["5e-4"]             # I = 5e-3: <E> inside the range of the CI ladder's E_final
  probe_force: "0.04"        # units of P d_L^2 (0.01 N at P = 2.5e7 Pa, as data/studies/ergodicity.yaml)
  strain: 0.3
  samples: 1000
  inherent_every: 50         # 20 quenches: the compare control runs too

anneal:
  schedules: {ladder: data/schedules/ci_ladder.ini}
compare:
  anneal: [ladder]           # the schedules whose leaves give E_final(T*)
  target_strain: 3           # exercises the extrapolation of the error bars
  discard: 0.2
  bootstrap: 200

report:                      # the run of the parametric MSD-AD figure
  parametric: {friction: frictional, phi: "0.6623", rate: "1e-2", force: "0.03"}
