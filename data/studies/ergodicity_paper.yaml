# The paper-length ergodicity study (scripts/run-study --paper; hours on 2 cores): the default
# study's system (data/studies/ergodicity.yaml) sheared to a strain of 10, 39 rungs x 1e5 steps of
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
    # T_eff's protocol (docs/ergodicity-test.md): the start-up (strain ~2) discarded, a lag window
    # of strain 1 (1.0e-3 s at I = 1e-3), 10 strains measured.
    strain: 12
    discard_strain: 2
    samples: 48000
    probe_force: 0.01        # [N]
    max_lag: 1.0e-3          # [s]: strain 1
    inherent_every: 120      # 400 quenches
  # The same shear at gentler rates toward rate -> 0 (compare --rate-shear): the lag window at the
  # same strain (max_lag x 1e-3/I), the same discard; the slowest sheared to strain 8 for its cost
  rates:
    - {inertial_number: 3.0e-4, strain: 12, samples: 48000}
    - {inertial_number: 1.0e-4, strain: 8, samples: 32000}
  ensemble:
    # 39 rungs T = 3 ... 240 (geometric, ratio 1.122): from below T_eff to the plateau of E_IS(T*)
    temperatures: [3, 3.367, 3.778, 4.24, 4.758, 5.34, 5.993, 6.725, 7.547, 8.469, 9.505, 10.67, 11.97, 13.43, 15.08, 16.92, 18.99, 21.31, 23.91, 26.83, 30.11, 33.79, 37.92, 42.56, 47.76, 53.6, 60.15, 67.5, 75.75, 85.01, 95.4, 107.1, 120.1, 134.8, 151.3, 169.8, 190.6, 213.9, 240]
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
    discard: 0.25           # of each energy series: the start-up (strain 2 of 8-12)
    bootstrap: 2000
    target_strain: 10
    target_seeds: 10
