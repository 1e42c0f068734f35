# The ergodicity study in seconds (tests/workflow/ergodicity_study.sh): every rule of
# workflow/rules/ergodicity.smk once, on the default study's 200-particle emulsion, sheared to a
# strain of 0.05, three rungs of replica exchange for a few thousand steps and the CI study's
# seconds-long T* ladder. Far too short to converge; it exercises the orchestration only.
# Run: scripts/run-study --study data/studies/ergodicity_ci.yaml
study: ergodicity-ci
results: results/ergodicity-ci
build: build-ci

ergodicity:
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  shear:
    strain: 0.05
    samples: 400
    probe_force: 0.01        # [N]
    max_lag: 0               # [s]: a sixteenth of the run
    inherent_every: 10       # 40 quenches (compare needs >= 20 after the discard)
  ensemble:
    temperatures: [90, 100, 110]
    steps: 2000
    swap_every: 20
    sample_every: 10
    quench_every: 100        # 20 quenches
    shorter_steps: 500
    shorter_quench_every: 20 # 25 quenches
    hot_steps: 200
    hot_seeds: [1]
    cold_seeds: [2]
    blocks: 4
  paper_method:
    schedule: data/schedules/ci_ladder.ini
    heating_schedule: null
  compare:
    discard: 0.2
    bootstrap: 200
    target_strain: 1
    target_seeds: 1
