# The default ergodicity study (scripts/run-study; about 8 minutes on 2 cores from a clean clone):
# the 200-particle frictionless emulsion at phi = 0.66 (data/scenes/emulsion_N200_phi0.66.ini for
# the packing and the shear; edwards_anneal's defaults for the paper's method), every run from
# the same prepared packing. The stages: prepare; shear with the Einstein probe for T_eff, the
# energy series and its inherent structures; the inherent-structure ensemble by replica exchange
# (the measure the test uses: a run from a hot start, the same 4x shorter, a run from the cold
# packing); the Makse-Kurchan cooling ladder of T* (the paper's method); compare both.
# Run: snakemake --profile workflow/profiles/local --configfile data/studies/ergodicity.yaml -j 2
# The paper-length study: data/studies/ergodicity_paper.yaml.
study: ergodicity
results: results/ergodicity
build: build-ci

ergodicity:
  scene: data/scenes/emulsion_N200_phi0.66.ini
  particles: 200             # the scene's N (resource requests only)
  shear:
    # The protocol measured for T_eff at this state (docs/ergodicity-test.md, "T_eff: window,
    # start-up, rate"): the state does not age, chi_z converges, but the MSD and the mobility
    # reach their long-time slopes only beyond strain ~0.25-1, and the start-up lasts strain ~2.
    # Here, in the default study's time: strain 5, the first strain discarded, a lag window of
    # strain 0.5 (5.0e-4 s at I = 1e-3, within ~5% of the strain-1 window's T_eff).
    strain: 5
    discard_strain: 1
    samples: 20000
    probe_force: 0.01        # Einstein route: permanent probe force [N] (f/(P d_L^2) = 0.04 for P = 2.4e7 Pa)
    max_lag: 5.0e-4          # longest lag of the MSD and AD fits [s]: strain 0.5
    inherent_every: 100      # observations between quenches to the inherent structure (200 quenches)
  ensemble:
    # replica_exchange, canonical mode: 33 rungs T = 3 ... 120 (units of E/N of the prepared
    # packing, geometric, ratio 1.122: neighbour acceptance 0.12-0.3), from below T_eff (3.6 here)
    # to above the crossing with the shear's <E_inherent> (near T = 75), so that the figure shows
    # the whole curve; quenched every quench_every steps, each quenched minimum analysed for the
    # flat measure (its Hessian, replica_exchange measure.basins); the production cut into
    # `blocks` blocks, the independent trunks of the errors and of the convergence tests
    temperatures: [3, 3.367, 3.778, 4.239, 4.757, 5.339, 5.991, 6.723, 7.545, 8.466, 9.501, 10.66, 11.96, 13.43, 15.07, 16.91, 18.97, 21.29, 23.89, 26.81, 30.09, 33.77, 37.89, 42.52, 47.72, 53.55, 60.09, 67.43, 75.67, 84.92, 95.29, 106.9, 120]
    steps: 24000
    swap_every: 50
    sample_every: 50
    quench_every: 1200       # 20 quenches per rung
    shorter_steps: 6000      # the cheaper protocol of the convergence test: 4x fewer steps,
    shorter_quench_every: 300  # quenched as often per run
    hot_steps: 5000          # steps of every replica at the top rung before a hot start
    hot_seeds: [1]           # runs from a hot start (the estimate; each with its 4x shorter twin)
    cold_seeds: [2]          # runs from the cold packing (the hysteresis test)
    blocks: 8
  paper_method:
    # A Makse-Kurchan cooling ladder of T* (written by tools/cooling_ladder.sh; its header holds
    # the arguments): per seed a trunk at T_aux = 1 cooled through T* = 100 30 10 3 1 0.3 0.1
    # (units of E/N of the prepared packing), a leaf at every rung annealing T_aux to 1e-12. Its
    # heating twin (data/schedules/heating_ladder.ini, the hysteresis test) doubles the study's
    # annealing time and is left out here (null); the paper-length study runs it. The same ladder
    # with 4x shorter segments is the convergence test in annealing length.
    schedule: data/schedules/cooling_ladder.ini
    shorter_schedule: data/schedules/cooling_ladder_shorter.ini
    heating_schedule: null
  compare:
    discard: 0.2
    bootstrap: 2000
    target_strain: 10        # the error bars are extrapolated to the paper-length study
    target_seeds: 10
