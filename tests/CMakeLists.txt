# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# unit: analytic and finite-difference oracles, brute-force cross-checks; < 1 s each.
add_executable(unit_tests
  unit/box_test.cpp
  unit/hertz_test.cpp
  unit/mindlin_test.cpp
  unit/contact_law_test.cpp
  unit/neighbor_list_test.cpp
  unit/running_stats_test.cpp
  unit/block_average_test.cpp
  unit/time_correlator_test.cpp
  unit/lammps_data_test.cpp
  unit/random_stream_test.cpp
  unit/h5_file_test.cpp
  unit/h5md_writer_test.cpp
  unit/config_test.cpp
  unit/herschel_bulkley_test.cpp
  unit/linear_response_test.cpp
  unit/linear_fit_test.cpp
  unit/state_archive_test.cpp
  unit/anchor_state_test.cpp
  unit/jammed_energy_test.cpp
  unit/schedule_test.cpp
  unit/energy_distribution_test.cpp
  unit/compactivity_test.cpp
  unit/ergodicity_test_test.cpp
  unit/convergence_test.cpp
  unit/inherent_structure_test.cpp
  unit/stationary_point_test.cpp
  unit/all_images_landscape_test.cpp
  unit/cubic_symmetry_test.cpp
  unit/metropolis_test.cpp
  unit/error_scaling_test.cpp
  unit/mindlin_rescaled_test.cpp
  unit/stability_monitor_test.cpp
  unit/self_scattering_test.cpp
  unit/checkpoint_test.cpp
  unit/compare_inputs_test.cpp
  unit/claims_test.cpp
  unit/importance_weights_test.cpp
  unit/mbar_test.cpp
  unit/flat_measure_test.cpp
  unit/basin_harmonics_test.cpp
  unit/z_calibration_test.cpp
)
target_include_directories(unit_tests PRIVATE support)
# clang (the ci-sanitize build): GoogleTest, GoogleMock and Eigen parsed once for the 40-odd unit
# test files, not once per file (162 -> 112 core-s). Not with GCC 12, where the same header order
# brings out a false -Warray-bounds in std::string's concatenation (basin_harmonics_test.cpp).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_precompile_headers(unit_tests PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry>)
endif()
# gmock: the matchers (HasSubstr, IsEmpty) are not all header-only; a Debug build references them.
target_link_libraries(unit_tests PRIVATE grantherm::core shear_md_config compare_lib study_claims GTest::gmock GTest::gtest_main GSL::gsl HDF5::HDF5)
target_compile_definitions(unit_tests PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
grantherm_set_warnings(unit_tests)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# physics: conservation laws, two-body closed forms, statistics of thermostats; < ~30 s each.
add_executable(physics_tests
  physics/collision_test.cpp
  physics/nve_energy_test.cpp
  physics/lees_edwards_flow_test.cpp
  physics/langevin_test.cpp
  physics/stiff_cases_test.cpp
  physics/packing_test.cpp
  physics/fdr_test.cpp
  physics/fdr_fluid_test.cpp
  physics/edwards_sampler_test.cpp
  physics/edwards_toy_test.cpp
  physics/replica_exchange_test.cpp
  physics/small_box_ensembles_test.cpp
  physics/small_box_flat_test.cpp
)
target_include_directories(physics_tests PRIVATE support)
target_link_libraries(physics_tests PRIVATE grantherm::core GTest::gtest_main GSL::gsl)
target_compile_definitions(physics_tests PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
grantherm_set_warnings(physics_tests)
gtest_discover_tests(physics_tests PROPERTIES LABELS physics TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# physics: shear_md's stages through its own run (run_shear.hpp), the output file read back; < ~20 s each.
add_executable(shear_md_physics_tests physics/relax_after_shear_test.cpp)
target_link_libraries(shear_md_physics_tests PRIVATE shear_md_config GTest::gtest_main)
grantherm_set_warnings(shear_md_physics_tests)
gtest_discover_tests(shear_md_physics_tests PROPERTIES LABELS physics TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# validation: slower, tighter statistical twins of physics tests (minutes); label validation, not run by CI.
add_executable(validation_tests validation/replica_exchange_validation_test.cpp validation/small_box_validation_test.cpp
  validation/fluid_fdr_validation_test.cpp validation/small_box_flat_validation_test.cpp)
target_include_directories(validation_tests PRIVATE support)
target_link_libraries(validation_tests PRIVATE grantherm::core GTest::gtest_main GSL::gsl)
target_compile_definitions(validation_tests PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
grantherm_set_warnings(validation_tests)
gtest_discover_tests(validation_tests PROPERTIES LABELS validation TIMEOUT 3600 DISCOVERY_TIMEOUT 60)

# cli: shear_md as a program — bad inputs (exit code 2, message, no output) and kill -9 + resume.
add_test(NAME cli.bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.sh $<TARGET_FILE:shear_md>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_inputs ${PROJECT_SOURCE_DIR}/data)
add_test(NAME cli.checkpoint_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/checkpoint_resume.sh $<TARGET_FILE:shear_md>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_checkpoint)
add_test(NAME cli.relax_after_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/relax_after_resume.sh $<TARGET_FILE:shear_md> ${CMAKE_CURRENT_BINARY_DIR}/cli_relax_after_resume)
add_test(NAME cli.stages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/stages.sh $<TARGET_FILE:shear_md> ${CMAKE_CURRENT_BINARY_DIR}/cli_stages)
add_test(NAME cli.cmake_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/install_consumer.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer ${CMAKE_CURRENT_BINARY_DIR}/cli_cmake_package)
add_test(NAME cli.help_version
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_version.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_help_version
                 $<TARGET_FILE:shear_md> $<TARGET_FILE:flow_curves> $<TARGET_FILE:edwards_anneal> $<TARGET_FILE:replica_exchange>
                 $<TARGET_FILE:enumerate_stationary> $<TARGET_FILE:anneal_ladder> $<TARGET_FILE:anneal_series>
                 $<TARGET_FILE:series_statistics> $<TARGET_FILE:compare> $<TARGET_FILE:study_report>)
add_test(NAME cli.prepare_friction
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/prepare_friction.sh $<TARGET_FILE:shear_md> ${CMAKE_CURRENT_BINARY_DIR}/cli_prepare_friction)
add_test(NAME cli.dilute_fdr
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/dilute_fdr.sh $<TARGET_FILE:shear_md> ${CMAKE_CURRENT_BINARY_DIR}/cli_dilute_fdr)
add_test(NAME cli.flow_curves
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/flow_curves.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:flow_curves>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_flow_curves)
add_test(NAME cli.threads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/threads.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:step_timing>
                 ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_threads $<IF:$<BOOL:${OpenMP_CXX_FOUND}>,openmp,serial>)
# Random kills from outside (tests/cli/random_kills.sh): 3 seeded moments per program in CI, 20
# (another seed) under the label validation.
set(GRANTHERM_KILL_SHEAR $<TARGET_FILE:shear_md> --particles.count 200 --packing.phi 0.66 --contact.friction 0.3
    --shear.strain 0.01 --measure.discard-strain 0.003 --output.samples 40 --output.snapshot-strain 0.003 --run.checkpoint-interval 0.2)
set(GRANTHERM_KILL_ANNEAL $<TARGET_FILE:edwards_anneal> --schedule ${CMAKE_CURRENT_SOURCE_DIR}/cli/anneal_tree_long.ini
    --particles.count 64 --packing.phi 0.68 --prepare.compression-time 30 --run.checkpoint-interval 0.2)
# replica_exchange resumes from its checkpoint; enumerate_stationary has none and reruns afresh
# (a kill must leave no output, and the rerun the same classes).
set(GRANTHERM_KILL_EXCHANGE $<TARGET_FILE:replica_exchange> --ladder.temperatures "1 1.05 1.1" --ladder.swap-every 20
    --measure.sample-every 20 --run.steps 8000 --measure.quench-every 100 --sampler.seed 1 --run.checkpoint-interval 0.2)
set(GRANTHERM_KILL_ENUMERATE $<TARGET_FILE:enumerate_stationary> --system.large-count 3 --system.small-count 3
    --enumerate.searches 4000)
add_test(NAME cli.random_kills_exchange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills_exchange.sh $<TARGET_FILE:shear_md>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_random_kills_exchange 3 1 -- ${GRANTHERM_KILL_EXCHANGE})
add_test(NAME cli.random_kills_enumerate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_random_kills_enumerate 3 1
                 /classes,/discovery,/weights -- ${GRANTHERM_KILL_ENUMERATE})
# Every program refuses an unusable --out before its work (exit 2, nothing written).
add_test(NAME cli.unusable_out
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/unusable_out.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:edwards_anneal>
                 $<TARGET_FILE:replica_exchange> $<TARGET_FILE:enumerate_stationary> $<TARGET_FILE:flow_curves>
                 $<TARGET_FILE:compare> $<TARGET_FILE:study_report> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_unusable_out)
add_test(NAME cli.random_kills
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_random_kills 3 1
                 /observables,/particles,/results -- ${GRANTHERM_KILL_SHEAR})
add_test(NAME cli.random_kills_anneal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_random_kills_anneal 3 1
                 /paths,/results,/prepared -- ${GRANTHERM_KILL_ANNEAL})
set_tests_properties(cli.bad_inputs cli.checkpoint_resume cli.relax_after_resume cli.stages cli.cmake_package cli.help_version cli.prepare_friction cli.dilute_fdr cli.flow_curves cli.threads cli.random_kills
                     cli.random_kills_anneal cli.random_kills_exchange cli.random_kills_enumerate cli.unusable_out PROPERTIES LABELS cli TIMEOUT 300)
# Real clients read what we write: Debian's python3 (not a virtualenv's) with python3-ase and
# python3-h5py (scripts/install-deps).
find_program(GRANTHERM_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRANTHERM_DEBIAN_PYTHON)
  find_program(GRANTHERM_DEBIAN_PYTHON NAMES python3)
endif()
add_test(NAME clients.ase
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/ase_client.sh $<TARGET_FILE:shear_md> ${GRANTHERM_DEBIAN_PYTHON}
                 ${CMAKE_CURRENT_BINARY_DIR}/clients_ase)
# The python package (python/grantherm) reads a shear_md file as h5dump does and refuses bad
# files; its documented example redraws the claims study's flow curves from runs.tsv.
add_test(NAME clients.python_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/python_package.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:replica_exchange>
                 ${GRANTHERM_DEBIAN_PYTHON}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/clients_python_package)
add_test(NAME clients.python_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/python_example.sh ${GRANTHERM_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/clients_python_example)
# LAMMPS reads what output.lammps writes: Debian's lmp (package lammps, scripts/install-deps) shears a
# sheared frictional packing from shear_md's data file, as shear_md does from the same file; P and
# sigma_xy must agree at step 0 (the positions alone, through our reader) and after the same 294 steps. A
# missing lmp fails the test, as does a file that lmp rejects or warns about.
add_executable(lammps_state clients/lammps_state.cpp)
target_link_libraries(lammps_state PRIVATE grantherm::core)
grantherm_set_warnings(lammps_state)
find_program(GRANTHERM_LMP NAMES lmp)
if(NOT GRANTHERM_LMP)
  set(GRANTHERM_LMP lmp)
endif()
add_test(NAME clients.lammps_round_trip
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/lammps_round_trip.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:lammps_state>
                 ${GRANTHERM_LMP} ${GRANTHERM_DEBIAN_PYTHON} ${CMAKE_CURRENT_BINARY_DIR}/clients_lammps_round_trip)
set_tests_properties(clients.ase clients.python_package clients.python_example clients.lammps_round_trip PROPERTIES LABELS cli TIMEOUT 120)
add_test(NAME validation.random_kills
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/validation_random_kills 20 2
                 /observables,/particles,/results -- ${GRANTHERM_KILL_SHEAR})
add_test(NAME validation.random_kills_anneal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/validation_random_kills_anneal 20 2
                 /paths,/results,/prepared -- ${GRANTHERM_KILL_ANNEAL})
add_test(NAME validation.random_kills_exchange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills_exchange.sh $<TARGET_FILE:shear_md>
                 ${CMAKE_CURRENT_BINARY_DIR}/validation_random_kills_exchange 20 2 -- ${GRANTHERM_KILL_EXCHANGE})
add_test(NAME validation.random_kills_enumerate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kills.sh ${CMAKE_CURRENT_BINARY_DIR}/validation_random_kills_enumerate 20 2
                 /classes,/discovery,/weights -- ${GRANTHERM_KILL_ENUMERATE})
set_tests_properties(validation.random_kills validation.random_kills_anneal validation.random_kills_exchange
                     validation.random_kills_enumerate PROPERTIES LABELS validation TIMEOUT 900)

# cli: edwards_anneal — bad schedules and inputs (exit code 2, message, no output); kill -9 + resume.
add_test(NAME cli.anneal_bad_schedules
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/anneal_bad_schedules.sh $<TARGET_FILE:edwards_anneal>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_anneal_bad ${PROJECT_SOURCE_DIR}/data)
add_test(NAME cli.anneal_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/anneal_resume.sh $<TARGET_FILE:edwards_anneal>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_anneal_resume)
set_tests_properties(cli.anneal_bad_schedules cli.anneal_resume PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.replica_exchange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/replica_exchange_cli.sh $<TARGET_FILE:replica_exchange>
                 $<TARGET_FILE:edwards_anneal> ${CMAKE_CURRENT_BINARY_DIR}/cli_replica_exchange)
set_tests_properties(cli.replica_exchange PROPERTIES LABELS cli TIMEOUT 300)

# cli: compare — a tiny real study gives a complete report; bad inputs give exit code 2 and no output.
add_test(NAME cli.compare_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_inputs.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:edwards_anneal>
                 $<TARGET_FILE:compare> ${CMAKE_CURRENT_BINARY_DIR}/cli_compare)
add_test(NAME cli.compare_ensemble
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_ensemble.sh $<TARGET_FILE:shear_md> $<TARGET_FILE:replica_exchange>
                 $<TARGET_FILE:compare> ${CMAKE_CURRENT_BINARY_DIR}/cli_compare_ensemble)
set_tests_properties(cli.compare_inputs cli.compare_ensemble PROPERTIES LABELS cli TIMEOUT 300)

# workflow: the study as a Snakemake workflow — the CI study end to end with the local
# profile, the paper study's dry run (job counts, resource requests), and the CI study through the
# SLURM profile on a single-node SLURM started by scripts/local-slurm (needs root).
add_test(NAME workflow.ci_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/ci_study.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_ci ${GRANTHERM_DEBIAN_PYTHON})
add_test(NAME workflow.paper_dry_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/paper_dry_run.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_paper_dry_run)
add_test(NAME workflow.slurm_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/slurm_study.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_slurm)
add_test(NAME workflow.assertions_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/assertions_selftest.sh)
# The ergodicity study through scripts/run-study (stages, verdicts, resume after a kill -9).
add_test(NAME workflow.ergodicity_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/ergodicity_study.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_ergodicity)
set_tests_properties(workflow.ci_study workflow.paper_dry_run workflow.slurm_study workflow.assertions_selftest
                     workflow.ergodicity_study PROPERTIES LABELS workflow TIMEOUT 600)
# The longest tests first (CTest orders by COST, here the measured seconds), so that two jobs
# do not end with one of them alone; the studies write disjoint files and may overlap.
set_tests_properties(workflow.slurm_study PROPERTIES COST 170)
set_tests_properties(workflow.ergodicity_study PROPERTIES COST 110)
set_tests_properties(workflow.ci_study PROPERTIES COST 90)
# The reports in a real browser: Debian's headless Chromium (chromium, chromium-driver and
# python3-selenium, scripts/install-deps) opens the CI study's page and the paper-method/ report
# of the ergodicity study, as the two tests above leave them (fixtures: they run first), at
# 1280x800 and saves each first screen as a PNG in clients_report_in_browser/.
add_test(NAME clients.report_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/report_in_browser.sh ${GRANTHERM_DEBIAN_PYTHON}
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_ci/results/report
                 ${CMAKE_CURRENT_BINARY_DIR}/workflow_ergodicity/results/report/paper-method
                 ${CMAKE_CURRENT_BINARY_DIR}/clients_report_in_browser)
set_tests_properties(workflow.ci_study PROPERTIES FIXTURES_SETUP ci_study_report)
set_tests_properties(workflow.ergodicity_study PROPERTIES FIXTURES_SETUP ergodicity_report)
set_tests_properties(clients.report_in_browser PROPERTIES LABELS cli TIMEOUT 120
                     FIXTURES_REQUIRED "ci_study_report;ergodicity_report")

# docs: every command in a fenced block of README.md and docs/ runs (or is listed as checked by
# hand in docs/commands-checked-by-hand.txt), and every relative link resolves.
add_test(NAME docs.check
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(docs.check PROPERTIES LABELS cli TIMEOUT 120)

# cli: enumerate_stationary — bad inputs (exit code 2, message, no output).
add_test(NAME cli.enumerate_bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/enumerate_bad_inputs.sh $<TARGET_FILE:enumerate_stationary>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_enumerate_bad)
set_tests_properties(cli.enumerate_bad_inputs PROPERTIES LABELS cli TIMEOUT 120)
