# The paper-length ergodicity study (scripts/run-study --paper; hours on 2 cores): the default
# study's system (data/studies/ergodicity.yaml) sheared to a strain of 10, 17 rungs x 1e5 steps of
# replica exchange from 3 hot and 2 cold starts, and the Makse-Kurchan ladders 2.5x longer with 10
# seeds and their heating twin.
# Run: snakemake --profile workflow/profiles/local --configfile data/studies/ergodicity_paper.yaml -j 2
study: ergodicity-paper
results: results/ergodicity-paper
build: build-ci

ergodicity:
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200
  shear:
    strain: 10
    samples: 40000
    probe_force: 0.01        # [N]
    max_lag: 6.3e-5          # [s]: the default study's sixteenth of its run
    inherent_every: 100      # 400 quenches
  ensemble:
    temperatures: [60, 65.43, 71.35, 77.81, 84.85, 92.53, 100.9, 110, 120, 130.9, 142.7, 155.6, 169.7, 185.1, 201.8, 220.1, 240]
    steps: 100000
    swap_every: 50
    sample_every: 50
    quench_every: 2500
    shorter_steps: 25000
    shorter_quench_every: 600
    hot_steps: 5000
    hot_seeds: [1, 2, 3]
    cold_seeds: [4, 5]
    blocks: 8
  paper_method:
    schedule: data/schedules/cooling_ladder_paper.ini
    shorter_schedule: data/schedules/cooling_ladder_paper_shorter.ini
    heating_schedule: data/schedules/heating_ladder_paper.ini
  compare:
    discard: 0.2
    bootstrap: 2000
    target_strain: 10
    target_seeds: 10
