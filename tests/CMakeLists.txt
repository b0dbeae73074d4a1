find_package(GTest REQUIRED)

add_executable(pdimpact_unit_tests
  unit/test_main.cpp
  unit/test_neighbor_search.cpp
  unit/test_bond_filter.cpp
  unit/test_pmb_patch.cpp
  unit/test_conservation.cpp
  unit/test_wave_speed.cpp
  unit/test_fracture_energy.cpp
  unit/test_deck_errors.cpp
  unit/test_units.cpp
  unit/test_boundary_conditions.cpp
  unit/test_node_sets.cpp
  unit/test_laminate.cpp
  unit/test_lamina_calibration.cpp
  unit/test_impactor.cpp
  unit/test_impactor_surface.cpp
  unit/test_short_range.cpp
  unit/test_lamina_model.cpp
  unit/test_hat_stringer.cpp
  unit/test_mixed_deck.cpp
  unit/test_partition.cpp
  unit/test_local_lattice_model.cpp
  unit/test_crack_faces.cpp
  unit/test_damaged_frames.cpp
  unit/test_transverse_modes.cpp
  unit/test_rate_term.cpp
  unit/test_probit_fit.cpp
  unit/test_snapshot_schedule.cpp
  unit/test_progress.cpp
  unit/test_interply_cohesive.cpp
  unit/test_stable_step.cpp
  unit/test_interply_inertia.cpp
)
target_link_libraries(pdimpact_unit_tests PRIVATE pdimpact_core GTest::gtest)
target_compile_definitions(pdimpact_unit_tests PRIVATE PDIMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(pdimpact_unit_tests PRIVATE -Wall -Wextra)
include(GoogleTest)
gtest_discover_tests(pdimpact_unit_tests
  PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_PROC_BIND=spread;OMP_PLACES=threads")

# CLI-level regression tests. Post-processing uses the system Python, which has h5py and numpy.
set(regression ${CMAKE_CURRENT_SOURCE_DIR}/regression)
# Folders include only folders below them (no cycles); physics folders never see the deck.
add_test(NAME source_layering
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME cli_bad_decks
  COMMAND ${regression}/check_bad_decks.sh $<TARGET_FILE:pdimpact> ${regression}/bad_decks)
add_test(NAME cli_bad_command_lines
  COMMAND ${regression}/check_bad_cli.sh $<TARGET_FILE:pdimpact> ${regression}/decks/v50_tiny.xml
          ${CMAKE_CURRENT_BINARY_DIR}/bad_cli)
# A fresh seed each run (printed, and rerun with --seed); 45 s of mutated decks.
add_test(NAME cli_fuzz_check
  COMMAND ${PDIMPACT_PYTHON} ${regression}/fuzz_check.py $<TARGET_FILE:pdimpact>
          ${CMAKE_CURRENT_BINARY_DIR}/fuzz ${regression}/decks/small_tension.xml
          ${regression}/decks/v50_tiny.xml ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_0.xml --budget 45)
add_test(NAME cli_output_reads_back
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_output.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/small_tension.xml ${CMAKE_CURRENT_BINARY_DIR}/output_check 4)
add_test(NAME cli_paraview_reads_output
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_paraview.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/small_tension.xml ${CMAKE_CURRENT_BINARY_DIR}/paraview_check 4)
add_test(NAME cli_paraview_reads_impact_output
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_paraview.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/paraview_impact_check auto)
set_tests_properties(cli_paraview_reads_output cli_paraview_reads_impact_output
                     PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME build_directory_guard
  COMMAND ${regression}/check_build_guard.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/build_guard)
# Seeding a run directory from a committed series and collecting it back (scripts/).
add_test(NAME series_results_round_trip
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_series_results.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/series_results_check)
add_test(NAME cli_bond_filter_precrack
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_precrack.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/precracked_plate.xml ${CMAKE_CURRENT_BINARY_DIR}/precrack_check)
add_test(NAME cli_threads_1_vs_2
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/small_tension.xml ${CMAKE_CURRENT_BINARY_DIR}/threads_check)
add_test(NAME cli_impact_outcomes_and_v50
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_impact_outcomes.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/impact_check
          10 120 --series)
add_test(NAME cli_shot_outcome_rules
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_shot_rules.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/v50_tiny.xml ${CMAKE_CURRENT_BINARY_DIR}/shot_rules)
add_test(NAME cli_impact_outcomes_laminate
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_impact_outcomes.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/impact_check_laminate 30.48 243.84 --balance 0.01)
add_test(NAME cli_impact_outcomes_stringer
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_impact_outcomes.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/impact_check_stringer 30.48 243.84 --balance 0.01)
add_test(NAME cli_threads_1_vs_2_impact
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/threads_impact)
add_test(NAME cli_threads_1_vs_2_stringer_noodle
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/threads_stringer --velocity "0 0 -800 ft/s")
add_test(NAME cli_threads_1_vs_2_rate_term
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/threads_rate
          --velocity "0 0 -800 ft/s" --rate-time "0.16 us")
add_test(NAME cli_threads_1_vs_2_interply_inertia
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/threads_inertia --velocity "0 0 -800 ft/s"
          --rate-time "0.16 us" --set "Solver/Interply Inertia=0.5" --end-time "0.1 ms"
          --set "Solver/Maximum Extension=0 s")
add_test(NAME cli_threads_1_vs_2_contact_substeps
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/threads_substeps --velocity "0 0 -800 ft/s"
          --set "Solver/Contact Substeps=2" --set "Solver/Interply Inertia=0.5"
          --set "Impactor/Contact Stiffness Factor=0.3" --set "Solver/Safety Factor=0.6")
add_test(NAME cli_checkpoint_restart
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/restart_check)
add_test(NAME cli_checkpoint_restart_laminate_rate_term
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/restart_laminate
          --velocity "0 0 -800 ft/s" --rate-time "0.16 us")
add_test(NAME cli_checkpoint_restart_interply_inertia
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/restart_inertia
          --velocity "0 0 -800 ft/s" --rate-time "0.16 us" --inertia 0.5)
add_test(NAME cli_checkpoint_restart_contact_substeps
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/restart_substeps
          --velocity "0 0 -800 ft/s" --substeps 2)
add_test(NAME cli_coupon_tension_0
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_coupon.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_0.xml ${CMAKE_CURRENT_BINARY_DIR}/coupon_0
          22.05 0.01578)
add_test(NAME cli_coupon_tension_90
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_coupon.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_90.xml ${CMAKE_CURRENT_BINARY_DIR}/coupon_90
          1.355 0.00715)
add_test(NAME cli_coupon_tension_quasi_isotropic
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_coupon.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_quasi_isotropic.xml
          ${CMAKE_CURRENT_BINARY_DIR}/coupon_qi 8.3575 0.00715 --modulus-only)
add_test(NAME cli_coupon_tension_plus_minus_45
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_coupon.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_plus_minus_45.xml
          ${CMAKE_CURRENT_BINARY_DIR}/coupon_pm45 0.68 0.01944 --modulus-only --shear)
add_test(NAME cli_delamination_mode_I
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_delamination.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/delamination/mode_I.xml ${CMAKE_CURRENT_BINARY_DIR}/mode_I 1.14)
add_test(NAME cli_delamination_mode_II
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_delamination.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/delamination/mode_II.xml ${CMAKE_CURRENT_BINARY_DIR}/mode_II 3.52)
add_test(NAME cli_delamination_dcb_growth
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_beam_delamination.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/delamination/dcb.xml ${CMAKE_CURRENT_BINARY_DIR}/dcb dcb 1.14)
add_test(NAME cli_coupon_off_axis_30
  COMMAND ${PDIMPACT_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/laminate_curves.py
          $<TARGET_FILE:pdimpact> off-axis ${CMAKE_CURRENT_BINARY_DIR}/fig5 --check)
add_test(NAME cli_coupon_strain_rates
  COMMAND ${PDIMPACT_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/laminate_curves.py
          $<TARGET_FILE:pdimpact> rates ${CMAKE_CURRENT_BINARY_DIR}/fig5 --check)
add_test(NAME cli_hertz_indentation
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_hertz.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/verification/hertz_sphere.xml ${CMAKE_CURRENT_BINARY_DIR}/hertz)
add_test(NAME cli_threads_1_vs_2_laminate
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_0.xml ${CMAKE_CURRENT_BINARY_DIR}/threads_laminate)
add_test(NAME cli_default_deck_checks
  COMMAND $<TARGET_FILE:pdimpact> check ${PROJECT_SOURCE_DIR}/xml/pmb_tension.xml)
add_test(NAME cli_check_report
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_check_report.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/pmb_tension.xml)
add_test(NAME cli_paper_layups_check
  COMMAND $<TARGET_FILE:pdimpact> check ${PROJECT_SOURCE_DIR}/xml/laminates/paper_layups.xml)
set_tests_properties(cli_paper_layups_check PROPERTIES
  PASS_REGULAR_EXPRESSION "laminate skin: .*A 2\\.[0-9]+e-16")
add_test(NAME parameter_reference_is_current
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pdimpact>
          -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/parameters.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/regression/compare_help.cmake)
set_tests_properties(cli_bad_decks cli_output_reads_back cli_default_deck_checks
  PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_PROC_BIND=spread;OMP_PLACES=threads")

# MPI: 2 ranks x 1 thread give the 1-rank results (compare_runs.py states the bound), and bad
# launches end every rank with a clear message.
set(PDIMPACT_MPIEXEC_2 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe --allow-run-as-root")
add_test(NAME mpi_1_vs_2_ranks_pmb
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/small_tension.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_pmb
          --mpiexec ${PDIMPACT_MPIEXEC_2})
add_test(NAME mpi_1_vs_2_ranks_laminate_coupon
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/coupons/tension_0.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_coupon
          --mpiexec ${PDIMPACT_MPIEXEC_2})
add_test(NAME mpi_1_vs_2_ranks_flat_panel_impact
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_flat
          --mpiexec ${PDIMPACT_MPIEXEC_2} --velocity "0 0 -800 ft/s")
add_test(NAME mpi_1_vs_2_ranks_stringer_impact
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/ranks_stringer
          --mpiexec ${PDIMPACT_MPIEXEC_2} --velocity "0 0 -800 ft/s")
# 3 ranks: a rank with two neighbours, cuts not at the middle (oversubscribed on 2 cores).
set(PDIMPACT_MPIEXEC_3 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 --oversubscribe --allow-run-as-root")
add_test(NAME mpi_1_vs_3_ranks_flat_panel_impact
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_flat_3
          --mpiexec ${PDIMPACT_MPIEXEC_3} --velocity "0 0 -800 ft/s")
# Each rank builds only its part of a PMB deck (issue 17): the set-up (mesh.h5's nodes,
# micromodulus, critical stretch and bonds per node; the checkpoint's bonds) as on one rank.
add_test(NAME mpi_1_vs_3_ranks_pmb_local_setup
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/pmb_two_lattices.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_local_setup
          --mpiexec ${PDIMPACT_MPIEXEC_3})
# A laminate built per rank: a double cantilever beam whose pre-crack (Delaminated) crosses the
# ranks' cuts (the node set's ghosts mark their bonds too).
add_test(NAME mpi_1_vs_3_ranks_laminate_delaminated
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/delamination/dcb.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_dcb
          --mpiexec ${PDIMPACT_MPIEXEC_3} --end-time "60 us")
add_test(NAME mpi_1_vs_2_ranks_rate_term
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_rate
          --mpiexec ${PDIMPACT_MPIEXEC_2} --velocity "0 0 -800 ft/s" --rate-time "0.16 us")
add_test(NAME mpi_1_vs_2_ranks_interply_inertia
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_inertia
          --mpiexec ${PDIMPACT_MPIEXEC_2} --velocity "0 0 -800 ft/s" --rate-time "0.16 us"
          --set "Solver/Interply Inertia=0.5")
add_test(NAME mpi_1_vs_2_ranks_contact_substeps
  COMMAND ${PDIMPACT_PYTHON} ${regression}/compare_runs.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/flat_panel_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_substeps
          --mpiexec ${PDIMPACT_MPIEXEC_2} --velocity "0 0 -800 ft/s"
          --set "Solver/Contact Substeps=2")
add_test(NAME mpi_bad_launches
  COMMAND ${regression}/check_bad_launches.sh $<TARGET_FILE:pdimpact> "${MPIEXEC_EXECUTABLE}"
          ${regression}/decks ${CMAKE_CURRENT_BINARY_DIR}/bad_launches)
add_test(NAME mpi_v50_series_and_resume
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_impact_outcomes.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_v50
          10 120 --series --mpiexec ${PDIMPACT_MPIEXEC_2})
add_test(NAME mpi_v50_ensemble_groups_and_resume
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_v50_ensemble.py $<TARGET_FILE:pdimpact>
          ${regression}/decks/v50_tiny.xml ${CMAKE_CURRENT_BINARY_DIR}/v50_ensemble
          --mpiexec ${PDIMPACT_MPIEXEC_2})
add_test(NAME mpi_full_disk_ends_every_rank
  COMMAND ${regression}/check_full_disk.sh $<TARGET_FILE:pdimpact> "${MPIEXEC_EXECUTABLE}"
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
set_tests_properties(mpi_full_disk_ends_every_rank PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME mpi_checkpoint_2_ranks_restart_1
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/pmb_plate_quick.xml ${CMAKE_CURRENT_BINARY_DIR}/ranks_restart
          --mpiexec ${PDIMPACT_MPIEXEC_2})
add_test(NAME mpi_checkpoint_2_ranks_restart_1_stringer_noodle
  COMMAND ${PDIMPACT_PYTHON} ${regression}/check_restart.py $<TARGET_FILE:pdimpact>
          ${PROJECT_SOURCE_DIR}/xml/impact/stringer_panel_quick.xml
          ${CMAKE_CURRENT_BINARY_DIR}/ranks_restart_stringer --mpiexec ${PDIMPACT_MPIEXEC_2}
          --velocity "0 0 -800 ft/s")
# Containers often forbid the ptrace-based single-copy transfers of Open MPI's shared-memory
# transport ("Read -1, expected ..."): copy through shared buffers instead (tests only).
set_tests_properties(mpi_1_vs_2_ranks_pmb mpi_1_vs_2_ranks_laminate_coupon
  mpi_1_vs_2_ranks_flat_panel_impact mpi_1_vs_2_ranks_stringer_impact
  mpi_1_vs_3_ranks_flat_panel_impact mpi_1_vs_2_ranks_rate_term mpi_1_vs_2_ranks_interply_inertia
  mpi_1_vs_2_ranks_contact_substeps mpi_bad_launches mpi_v50_series_and_resume
  mpi_v50_ensemble_groups_and_resume mpi_full_disk_ends_every_rank mpi_checkpoint_2_ranks_restart_1
  mpi_checkpoint_2_ranks_restart_1_stringer_noodle PROPERTIES ENVIRONMENT "OMPI_MCA_btl_vader_single_copy_mechanism=none")
