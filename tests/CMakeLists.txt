add_executable(nlgran_tests
  test_main.cpp
  test_scene.cpp
  test_contact.cpp
  test_neighbor_list.cpp
  test_packing.cpp
  test_lees_edwards.cpp
  test_plane_shear.cpp
  test_msd.cpp
  test_local_law_fit.cpp
  test_run_file.cpp
  test_fluidity_steady.cpp
  test_fluidity_dynamic.cpp
  test_scaling_model.cpp
  test_predict.cpp
  test_walled_flow.cpp
  test_compare.cpp
  test_steadiness.cpp
  test_strip_profiles.cpp
  test_inclined_plane.cpp
  test_gradient_model.cpp
  test_study.cpp)
target_link_libraries(nlgran_tests PRIVATE nlgran_dem nlgran_compare nlgran_continuum nlgran_core Catch2::Catch2)
# Each test case becomes a CTest test run by its name. A name holding ';' became several tests
# (a CMake list), each matching no test case and passing: five test cases went unrun that way.
# A test that runs no test case now fails.
catch_discover_tests(nlgran_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No test cases matched")

# The command line: bad input gives one line, a non-zero exit and no output file.
add_test(NAME cli_refusals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals.sh $<TARGET_FILE:nlgran>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Long validation runs: ctest -L validation
add_test(NAME validation_plane_shear_local_law
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/plane_shear_local_law.sh $<TARGET_FILE:nlgran>
                 ${PROJECT_SOURCE_DIR}/scenes/validation ${CMAKE_BINARY_DIR}/validation)
set_tests_properties(validation_plane_shear_local_law PROPERTIES LABELS validation TIMEOUT 7200)

# run -> predict -> compare on a tiny flow; the report's schema; a broken run file.
add_test(NAME cli_compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_compare.sh $<TARGET_FILE:nlgran>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Stop a real run with SIGINT, resume it: identical to a run never stopped.
add_test(NAME cli_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_resume.sh $<TARGET_FILE:nlgran>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME validation_walled_flows
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/walled_flows.sh $<TARGET_FILE:nlgran>
                 ${PROJECT_SOURCE_DIR}/scenes/validation ${CMAKE_BINARY_DIR}/validation)
set_tests_properties(validation_walled_flows PROPERTIES LABELS validation TIMEOUT 7200)
# Its creep check judges profiles whose verdict is known.
add_test(NAME walled_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_walled_check.py)
# The inclined plane's logistic fit of H_stop on outcomes drawn from a known law.
add_test(NAME inclined_hstop_fit COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_inclined_hstop.py)

# Every shipped scene is valid.
add_test(NAME scenes_valid COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes_valid.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes)

# Faults and hostile inputs (full disk through an LD_PRELOAD library, damaged files, outputs that
# are inputs, stops during the compaction, scenes that cannot run, command-line limits).
add_library(nlgran_disk_full MODULE faults/disk_full.c)
target_link_libraries(nlgran_disk_full PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME cli_faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_faults.sh $<TARGET_FILE:nlgran>
         ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:nlgran_disk_full>)

# Seeded mutation fuzzing of scenes, run files and checkpoints: never a crash, never exit 1.
add_test(NAME fuzz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.py $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes/quick)
set_tests_properties(fuzz PROPERTIES TIMEOUT 900)

# The MSD measurements across runs of one flow (caging verdicts, onset, D/(dv d)): ctest -L validation
add_test(NAME validation_caging
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/caging.sh $<TARGET_FILE:nlgran>
                 ${PROJECT_SOURCE_DIR}/scenes/validation ${CMAKE_BINARY_DIR}/validation/caging)
set_tests_properties(validation_caging PROPERTIES LABELS validation TIMEOUT 7200)

# Error bars against the scatter of independent seeds (quick PSG, PS at I = 0.002): ctest -L validation
add_test(NAME validation_error_bars
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/error_bars.sh $<TARGET_FILE:nlgran>
                 ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_BINARY_DIR}/validation/error_bars)
set_tests_properties(validation_error_bars PROPERTIES LABELS validation TIMEOUT 7200)

# The quick scenes' run files bit for bit as the references in tests/golden (one thread). Only in
# the configuration that made them (Release, -march=native): other flags round differently.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NLGRAN_NATIVE AND NOT NLGRAN_SANITIZE)
  add_test(NAME golden_runs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_runs.sh $<TARGET_FILE:nlgran>
           ${PROJECT_SOURCE_DIR}/scenes/quick ${CMAKE_CURRENT_SOURCE_DIR}/golden)
  set_tests_properties(golden_runs PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # and on two threads (PS and PSG): the threads' split of the passes, their waits and the
  # reduction's order; PROCESSORS 2 as threads_independent below
  add_test(NAME golden_runs_two_threads COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_runs.sh $<TARGET_FILE:nlgran>
           ${PROJECT_SOURCE_DIR}/scenes/quick ${CMAKE_CURRENT_SOURCE_DIR}/golden/two-threads --threads 2)
  set_tests_properties(golden_runs_two_threads PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 PROCESSORS 2)
endif()

# mu(I) of the Hertz-Mindlin law against the linear law's at the same rigidity (PS, two I).
add_test(NAME contact_laws_mu COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/contact_laws_mu.sh $<TARGET_FILE:nlgran>)
set_tests_properties(contact_laws_mu PROPERTIES TIMEOUT 600)

# Inclined plane: H_stop(theta) by DEM (bisection on H) and by ngf-dynamic and gradient, and
# Pouliquen's flow rule of thicker layers (28-35 core-minutes measured: 18 of bisection, 5 seeds per
# thickness, 10-17 of flow-rule runs, the larger numbers on cores shared with other runs):
# ctest -L validation
add_test(NAME validation_inclined_plane
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/inclined_hstop.py $<TARGET_FILE:nlgran>
                 ${CMAKE_BINARY_DIR}/validation/inclined 19 21 24)
set_tests_properties(validation_inclined_plane PROPERTIES LABELS validation TIMEOUT 7200)

# nlgran study: the tiny set (runs, reuse, resume, refusal, every claim and figure; ~40 s)
add_test(NAME study_tiny COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_tiny.sh $<TARGET_FILE:nlgran>)
# (its two jobs run one thread each: it shares the cores without the spinning barriers of the
# two-thread tests, which run alone: threads_independent, lammps_cross_check)
set_tests_properties(study_tiny PROPERTIES TIMEOUT 600)
# ... and scenes/study-quick (every geometry; ctest -L validation)
add_test(NAME validation_study_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/study_quick.sh $<TARGET_FILE:nlgran> ${CMAKE_BINARY_DIR}/validation/study-quick)
set_tests_properties(validation_study_quick PROPERTIES LABELS validation TIMEOUT 3600)

# predict --stress FILE: a stress profile from outside (CSV, HDF5) against the scene's statics
add_test(NAME cli_predict_stress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_predict_stress.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes)

# The Python module (when built): equal to the command line, and the files' arrays exactly
if(NLGRAN_PYTHON_MODULE)
  add_test(NAME python_module COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_module.py ${CMAKE_BINARY_DIR}
           $<TARGET_FILE:nlgran> ${CMAKE_CURRENT_SOURCE_DIR}/golden/psg-H20.h5)
endif()

# --set table.key=value over a scene's keys
add_test(NAME cli_set COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_set.sh $<TARGET_FILE:nlgran> ${PROJECT_SOURCE_DIR}/scenes)

# Self-describing files: units, descriptions, dimension scales, UTF-8 strings, integer counts;
# version-1 run files still read
add_test(NAME file_formats COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/file_formats.sh $<TARGET_FILE:nlgran>
         ${CMAKE_CURRENT_SOURCE_DIR}/golden ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/data/run-v1-ps.h5
         ${CMAKE_CURRENT_SOURCE_DIR}/data/run-v2-ps.h5)

# nlgran scene --template: every geometry's template runs, and its printed defaults are the defaults
add_test(NAME cli_scene_template COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_scene_template.sh $<TARGET_FILE:nlgran>)

# Configurations in and out: trajectory frames, export-config, run.initial, refusals
add_test(NAME cli_configuration COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_configuration.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes)

# The same scene on 1 and 2 threads: profiles within their errors
add_test(NAME threads_independent COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads_independent.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/golden)
# PROCESSORS 2: it runs alone under ctest -j2. A two-thread run sharing its cores with another
# process spends its waits spinning (measured with the OpenMP team of before: the quick PS on 2
# threads, 5.1 s alone, 17.3 s beside one busy core); CI timed this test out at 300 s beside
# mpirun -np 2.
set_tests_properties(threads_independent PROPERTIES TIMEOUT 300 PROCESSORS 2)

# nlgran against LAMMPS through export-lammps / import-lammps (PS, I = 0.05; skipped without LAMMPS)
# small case: the quick PS (402 grains, 200 t_i) against its golden nlgran run, within statistics
add_test(NAME lammps_cross_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps_cross_check.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes/quick/ps-H20-I0.05.toml ${CMAKE_CURRENT_SOURCE_DIR}/golden/ps-H20-I0.05.h5)
set_tests_properties(lammps_cross_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2)
# the contact law, nlgran against LAMMPS: three grains, an oblique impact and a wall impact
add_test(NAME lammps_collisions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps_collisions.sh $<TARGET_FILE:nlgran>)
set_tests_properties(lammps_collisions PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# validation: PS H = L = 40 at I = 0.05 (1600 grains, 500 t_i), mu within 3% and I within 5%
add_test(NAME validation_lammps_ps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps_cross_check.sh $<TARGET_FILE:nlgran>
         ${PROJECT_SOURCE_DIR}/scenes/validation/ps-H40-I0.05.toml --strict)
set_tests_properties(validation_lammps_ps PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 3600 PROCESSORS 2)
# validation: the quick PSG and PF, three seeds by each engine, at dt_fraction = 0.01 (at the
# default 0.02 LAMMPS's PSG creeps 23% faster than at 0.01, nlgran's moves by 3%: docs/lammps.md)
foreach(flow psg-H20 pf-H20)
  add_test(NAME validation_lammps_${flow} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps_ensemble.sh $<TARGET_FILE:nlgran>
           ${PROJECT_SOURCE_DIR}/scenes/quick/${flow}.toml 3)
  set_tests_properties(validation_lammps_${flow} PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 3600 PROCESSORS 2
                       ENVIRONMENT "SET=--set run.dt_fraction=0.01")
endforeach()
# The longest tests start first (CTest runs a higher COST earlier; a clean clone has no timings
# of earlier runs, and in list order fuzz and study_tiny began last and ran alone at the end).
# COST: about the most seconds each took in the clean-clone CI runs on the 2-core family-25 VM.
set(long_tests study_tiny 230 lammps_cross_check 105 fuzz 90 cli_resume 60 golden_runs 55 threads_independent 45
               golden_runs_two_threads 25 contact_laws_mu 20)
while(long_tests)
  list(POP_FRONT long_tests t cost)
  if(TEST ${t})  # the golden runs exist only in native builds
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
endwhile()
