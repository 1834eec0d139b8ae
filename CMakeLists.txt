cmake_minimum_required(VERSION 3.25)
project(nlgran VERSION 0.2.5 LANGUAGES C CXX)   # C: FindHDF5 compiles a C probe

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NLGRAN_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(NLGRAN_BUILD_TESTS "Build the tests" ON)
option(NLGRAN_BUILD_BENCH "Build the benchmarks" ON)
option(NLGRAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (any finding aborts)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX HL)               # HL: dimension scales (H5DS)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode kinsol)
find_package(ZLIB REQUIRED)                      # crc32 of checkpoints and HDF5 files

add_compile_options(-Wall -Wextra -Wpedantic)
if(NLGRAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NLGRAN_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
add_compile_options($<$<CONFIG:Release>:-O3>)

# core: scene, units, profile tables, HDF5 and TOML I/O
add_library(nlgran_core
  core/scene.cpp
  core/h5_file.cpp
  core/run_file.cpp
  core/stress_file.cpp
  core/provenance.cpp
  core/prediction_file.cpp
  core/quantities.cpp
  core/json_writer.cpp)
target_include_directories(nlgran_core PUBLIC ${PROJECT_SOURCE_DIR})
# the commit, regenerated at every build (cmake/commit.cmake rewrites it only when it changed)
add_custom_target(nlgran_commit_header
                  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/nlgran_commit.h
                          -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
                  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/nlgran_commit.h)
add_dependencies(nlgran_core nlgran_commit_header)
target_include_directories(nlgran_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(nlgran_core PUBLIC NLGRAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(nlgran_core PUBLIC tomlplusplus::tomlplusplus hdf5::hdf5 hdf5::hdf5_hl Eigen3::Eigen ZLIB::ZLIB)

# dem: the discrete-element engine and its measurements (no I/O)
add_library(nlgran_dem
  dem/contact_laws/linear.cpp
  dem/contact_laws/hertz.cpp
  dem/packing.cpp
  dem/neighbor_list.cpp
  dem/strip_profiles.cpp
  dem/msd_recorder.cpp
  dem/diffusivity_fit.cpp
  dem/geometries/plane_shear.cpp
  dem/geometries/plane_shear_gravity.cpp
  dem/geometries/poiseuille.cpp
  dem/geometries/inclined_plane.cpp
  dem/geometries/registry.cpp
  dem/walled_channel.cpp
  dem/local_law_fit.cpp
  dem/flow_measurement.cpp
  dem/rough_wall.cpp
  dem/cage_tracker.cpp
  dem/feasibility.cpp
  dem/steadiness.cpp
  dem/configuration.cpp)
target_include_directories(nlgran_dem PUBLIC ${PROJECT_SOURCE_DIR})
# The measurements' statistics round the same on every x86 machine: GCC contracts a*b+c into one
# FMA as -mtune (native) and the vector width decide (the FMA is left out of chains of sums for
# znver3, not for other CPUs), and under -ffp-contract=off GCC 12 still fused a*b-c*d in one of
# the force pass's loops (the same two products, results 1 ulp apart; taken to be the
# straight-line vectoriser, not proven); these files get neither, so a run's diffusivities, fits,
# error bars and trends depend only on its trajectory (the golden runs compare run files bit for
# bit).
set_source_files_properties(dem/strip_profiles.cpp dem/msd_recorder.cpp dem/diffusivity_fit.cpp dem/local_law_fit.cpp
                            dem/flow_measurement.cpp dem/cage_tracker.cpp dem/steadiness.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-tree-slp-vectorize")
target_link_libraries(nlgran_dem PUBLIC OpenMP::OpenMP_CXX Threads::Threads Eigen3::Eigen)

# continuum: the local law, non-local fluidity (steady; dynamic with SUNDIALS) and scaling models
add_library(nlgran_continuum
  continuum/grid.cpp
  continuum/stress_profile.cpp
  continuum/m_matrix_tridiagonal.cpp
  continuum/fluidity_steady.cpp
  continuum/fluidity_dynamic.cpp
  continuum/reaction_diffusion.cpp
  continuum/scaling_model.cpp
  continuum/predict.cpp
  continuum/models/local.cpp
  continuum/models/ngf.cpp
  continuum/models/ngf_dynamic.cpp
  continuum/models/scaling.cpp
  continuum/models/gradient.cpp
  continuum/models/registry.cpp
  continuum/convergence.cpp
  continuum/run_stress.cpp)
target_include_directories(nlgran_continuum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nlgran_continuum PUBLIC SUNDIALS::cvode SUNDIALS::kinsol)

# compare: scores of the models against a run, fits, the study's checks (no I/O)
add_library(nlgran_compare
  compare/score.cpp
  compare/model_fits.cpp
  compare/paper_checks.cpp
  compare/compare_run.cpp
  compare/study.cpp)
target_include_directories(nlgran_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nlgran_compare PUBLIC nlgran_continuum Eigen3::Eigen)
target_compile_options(nlgran_compare PRIVATE -Wno-maybe-uninitialized)  # inside Eigen's LM with -march=native

# the demo's scene, built into the program so that `nlgran demo` runs from any directory
set(DEMO_SCENE_FILE scenes/quick/psg-H20.toml)
file(READ ${PROJECT_SOURCE_DIR}/${DEMO_SCENE_FILE} DEMO_SCENE_TEXT)
configure_file(apps/demo_scene.h.in ${PROJECT_BINARY_DIR}/generated/apps/demo_scene.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${DEMO_SCENE_FILE})

add_executable(nlgran
  apps/main.cpp
  apps/cmd_run.cpp
  apps/cmd_fit_local.cpp
  apps/cmd_predict.cpp
  apps/cmd_compare.cpp
  apps/cmd_demo.cpp
  apps/cmd_study.cpp
  apps/cmd_scene.cpp
  apps/cmd_lammps.cpp
  apps/lammps_bridge.cpp
  apps/configuration_file.cpp
  apps/plot_script.cpp
  apps/prediction_plots.cpp
  apps/study_report.cpp
  apps/report_writer.cpp
  apps/checkpoint_file.cpp
  apps/progress_line.cpp)
target_include_directories(nlgran PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(nlgran PRIVATE nlgran_dem nlgran_compare nlgran_continuum nlgran_core CLI11::CLI11 ZLIB::ZLIB)

# The Python module (build/python/nlgran*.so) for Debian's /usr/bin/python3, when pybind11 is there.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's: numpy, h5py)")
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_Development_FOUND AND NOT NLGRAN_SANITIZE)
  set_target_properties(nlgran_core nlgran_continuum PROPERTIES POSITION_INDEPENDENT_CODE ON)
  pybind11_add_module(nlgran_python python/nlgran_module.cpp)
  set_target_properties(nlgran_python PROPERTIES OUTPUT_NAME nlgran LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_link_libraries(nlgran_python PRIVATE nlgran_continuum nlgran_core)
  set(NLGRAN_PYTHON_MODULE ON)
else()
  message(STATUS "pybind11 or the Python 3 headers not found: the Python module is not built")
endif()

if(NLGRAN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
if(NLGRAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

