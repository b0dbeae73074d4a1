add_library(pdimpact_core
  core/units.cpp
  input/schema.cpp
  input/validate.cpp
  input/deck.cpp
  input/xml_check.cpp
  input/deck_fingerprint.cpp
  input/deck_report.cpp
  geometry/hat_noodle.cpp
  geometry/hat_profile.cpp
  geometry/region.cpp
  geometry/lattice_nodes.cpp
  geometry/node_writer.cpp
  geometry/node_set.cpp
  family/bond_list.cpp
  family/bond_filter.cpp
  material/pmb.cpp
  material/pmb_properties.cpp
  material/laminate.cpp
  material/strength_scatter.cpp
  material/lamina.cpp
  material/laminate_definition.cpp
  material/lamina_calibration.cpp
  material/lamina_model.cpp
  material/mixed_model.cpp
  solver/pmb_bond_force.cpp
  solver/bond_model.cpp
  solver/pmb_model.cpp
  solver/lamina_bond_model.cpp
  solver/lamina_forces.cpp
  solver/viscous_step.cpp
  solver/interply_inertia.cpp
  solver/lamina_damage.cpp
  contact/rigid_impactor.cpp
  contact/impactor_shapes.cpp
  contact/impactor_surface.cpp
  contact/impactor_path.cpp
  contact/shot_outcome.cpp
  contact/short_range_forces.cpp
  solver/boundary_conditions.cpp
  solver/integrator.cpp
  output/atomic_file.cpp
  output/hdf5_file.cpp
  output/field_writer.cpp
  output/history_writer.cpp
  setup/material_input.cpp
  setup/laminate_input.cpp
  setup/region_shape.cpp
  setup/region_input.cpp
  setup/node_set_input.cpp
  setup/boundary_condition_input.cpp
  setup/impactor_input.cpp
  setup/short_range_input.cpp
  setup/strength_scatter_input.cpp
  setup/time_control_input.cpp
  setup/output_input.cpp
  setup/bond_filter_input.cpp
  setup/memory_estimate.cpp
  setup/model_description.cpp
  driver/deck_schema.cpp
  driver/simulation.cpp
  driver/run.cpp
  driver/run_observers.cpp
  driver/probit_fit.cpp
  driver/progress.cpp
  driver/check_report.cpp
  driver/checkpoint.cpp
  driver/stable_step_estimate.cpp
  driver/ballistic_limit.cpp
  driver/shot_table.cpp
  parallel/comm.cpp
  parallel/exact_sum.cpp
  parallel/decomposition.cpp
  parallel/halo.cpp
  parallel/partition.cpp
  parallel/local_model.cpp
  parallel/lattice_partition.cpp
  parallel/local_lattice_model.cpp
  parallel/gather.cpp
)
# The version source is written at every build (cmake/WriteVersion.cmake), changed only when the
# commit is.
set(PDIMPACT_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(pdimpact_version
  COMMAND ${CMAKE_COMMAND} -D SOURCE_DIR=${PROJECT_SOURCE_DIR} -D VERSION=${PROJECT_VERSION}
          -D OUT=${PDIMPACT_VERSION_SOURCE} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${PDIMPACT_VERSION_SOURCE})
target_sources(pdimpact_core PRIVATE ${PDIMPACT_VERSION_SOURCE})
add_dependencies(pdimpact_core pdimpact_version)
target_include_directories(pdimpact_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(pdimpact_core SYSTEM PUBLIC ${Trilinos_INCLUDE_DIRS}
  ${Trilinos_TPL_INCLUDE_DIRS} ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(pdimpact_core PUBLIC ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES}
  OpenMP::OpenMP_CXX MPI::MPI_CXX MPI::MPI_C ${HDF5_C_LIBRARIES})
target_compile_definitions(pdimpact_core PUBLIC ${HDF5_C_DEFINITIONS})
# No errno from sqrt: lets the bond loops vectorise; pdimpact never reads errno.
target_compile_options(pdimpact_core PRIVATE -Wall -Wextra -fno-math-errno)
if(PDIMPACT_NATIVE)
  target_compile_options(pdimpact_core PUBLIC -march=native)
endif()

set(PDIMPACT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py and matplotlib")
add_executable(pdimpact main.cpp)
target_compile_definitions(pdimpact PRIVATE PDIMPACT_PYTHON="${PDIMPACT_PYTHON}"
  PDIMPACT_PLOT_V50="${PROJECT_SOURCE_DIR}/scripts/plot_v50.py")
target_link_libraries(pdimpact PRIVATE pdimpact_core)
target_compile_options(pdimpact PRIVATE -Wall -Wextra)
