find_package(GTest REQUIRED)
include(GoogleTest)

add_library(mmbench_test_support STATIC support/twin.cc support/cli.cc support/plant_terms.cc
            support/synthetic_ablation.cc)
target_link_libraries(mmbench_test_support PUBLIC mmbench_core GTest::gtest)
target_compile_definitions(mmbench_test_support PRIVATE MMBENCH_BINARY="$<TARGET_FILE:mmbench>")
target_include_directories(mmbench_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# one executable per stage of the pipeline; tests/ mirrors src/ and controllers/. A
# parameterised test is named by its instantiation's name generator, without the bytes of its
# parameter (NO_PRETTY_VALUES)
function(mmbench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mmbench_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MMBENCH_BINARY="$<TARGET_FILE:mmbench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

mmbench_test(config_test scenario/config_test.cc)
mmbench_test(tune_test tune/search_space_test.cc tune/tune_cli_test.cc)
mmbench_test(model_test model/nominal_model_test.cc model/coupling_test.cc
             model/base_reaction_test.cc model/tilted_base_reaction_test.cc
             model/plant_urdf_test.cc)
mmbench_test(scene_test scene/wall_test.cc scene/wall_law_test.cc scene/link_wall_test.cc
             scene/arm_geometry_test.cc)
mmbench_test(sim_test sim/hold_test.cc sim/experiment_test.cc sim/task_reference_test.cc
             sim/base_motion_test.cc sim/sensor_noise_test.cc sim/suspension_test.cc
             sim/time_limit_test.cc)
mmbench_test(sensors_test sensors/error_channel_test.cc sim/sensor_models_test.cc
             support/allocation_counter.cc)
mmbench_test(cli_test cli/cli_test.cc cli/input_test.cc cli/exit_codes_test.cc)
mmbench_test(metrics_test metrics/metrics_test.cc)
mmbench_test(stats_test stats/distributions_test.cc)
mmbench_test(batch_test batch/ablation_test.cc batch/paired_test.cc batch/findings_test.cc)
mmbench_test(sweep_test batch/sweep_test.cc)
mmbench_test(kill_test batch/kill_test.cc)
# output folders; a full disk through a preloaded write()/close() that fail with ENOSPC
add_library(full_disk MODULE support/full_disk.cc)
target_link_libraries(full_disk PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(full_disk PRIVATE -fno-sanitize=all)  # preloaded: no sanitizer runtime
target_link_options(full_disk PRIVATE -fno-sanitize=all)
mmbench_test(output_dir_test cli/output_dir_test.cc)
target_compile_definitions(output_dir_test PRIVATE FULL_DISK_SHIM="$<TARGET_FILE:full_disk>")
add_dependencies(output_dir_test full_disk)
mmbench_test(coupling_test studies/coupling_validation_test.cc)
mmbench_test(render_test render/render_test.cc render/render_cli_test.cc
             render/frame_grid_test.cc render/ablation_render_test.cc
             render/picture_parts_test.cc)
target_link_libraries(render_test PRIVATE mmbench_render PkgConfig::LIBPNG)
mmbench_test(robot_import_test robot_import/import_test.cc robot_import/import_errors_test.cc
             robot_import/import_names_test.cc robot_import/import_hold_test.cc
             robot_import/import_inertia_test.cc robot_import/import_gains_test.cc
             robot_import/import_limits_test.cc
             robot_import/import_task_test.cc robot_import/mesh_simplify_test.cc
             robot_import/mount_search_test.cc robot_import/pose_solver_test.cc
             robot_import/reference_path_test.cc
             robot_import/test_robot.cc)
# public arm descriptions imported alone and wiped for 65 s under C1 and C4 (label long: two
# full-length runs per arm)
add_executable(public_arms_test robot_import/public_arms_test.cc)
target_link_libraries(public_arms_test PRIVATE mmbench_test_support GTest::gtest_main)
target_compile_definitions(public_arms_test PRIVATE MMBENCH_BINARY="$<TARGET_FILE:mmbench>")
gtest_discover_tests(public_arms_test DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                     PROPERTIES LABELS long TIMEOUT 300)
mmbench_test(picture_layout_test render/nice_axis_test.cc render/composite_instants_test.cc)
target_link_libraries(picture_layout_test PRIVATE mmbench_render)
mmbench_test(report_test report/report_test.cc)
target_link_libraries(report_test PRIVATE mmbench_report)
mmbench_test(controllers_test controllers/filters_test.cc controllers/task_impedance_test.cc
             controllers/task_terms_test.cc controllers/update_allocation_test.cc
             controllers/redundant_test.cc controllers/force_controllers_test.cc
             controllers/osc_hybrid_test.cc
             support/allocation_counter.cc)

# controller plug-ins: the example of examples/cpp_controller built in the tree, and ones that
# must be refused
add_library(task_pd_plugin MODULE ${CMAKE_SOURCE_DIR}/examples/cpp_controller/task_pd.cc)
target_link_libraries(task_pd_plugin PRIVATE mmbench_core)
# plug-ins of one source, one per definition PREFIX_KIND (upper case)
function(mmbench_plugin_variants source prefix)
  foreach(kind ${ARGN})
    add_library(${prefix}_${kind} MODULE ${source})
    string(TOUPPER "${prefix}_${kind}" definition)
    target_compile_definitions(${prefix}_${kind} PRIVATE ${definition})
    target_link_libraries(${prefix}_${kind} PRIVATE mmbench_core)
    list(APPEND MMBENCH_PLUGIN_TARGETS ${prefix}_${kind})
  endforeach()
  set(MMBENCH_PLUGIN_TARGETS ${MMBENCH_PLUGIN_TARGETS} PARENT_SCOPE)
endfunction()
mmbench_plugin_variants(controllers/plugins/refused_plugin.cc refused
                        other_abi scenario_key built_in_id unsafe_id no_controller bad_tuning
                        throws)
# and ones whose controllers misbehave at run time
mmbench_plugin_variants(controllers/plugins/misbehaving_plugin.cc misbehaving
                        nan_torque inf_torque resized_tau null_factory factory_throws_int
                        registration_throws_int)
mmbench_test(plugin_test controllers/plugin_test.cc)
target_compile_definitions(plugin_test PRIVATE
  TASK_PD_PLUGIN="$<TARGET_FILE:task_pd_plugin>"
  REFUSED_PLUGIN_DIR="$<TARGET_FILE_DIR:refused_other_abi>")
add_dependencies(plugin_test task_pd_plugin ${MMBENCH_PLUGIN_TARGETS})

# the README's route for a plug-in, literally: install, build examples/cpp_controller against
# the installed package, rank it in an ablation (30 runs; label long: the sanitized suite, whose
# plugin_test covers the same code, leaves it out)
add_test(NAME plugin_route
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plugin_route_test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(plugin_route PROPERTIES TIMEOUT 600 LABELS long RESOURCE_LOCK install)

# smoke tests of the binary itself
add_test(NAME mmbench_help COMMAND mmbench --help)
add_test(NAME mmbench_version COMMAND mmbench --version)
set_tests_properties(mmbench_version PROPERTIES
  PASS_REGULAR_EXPRESSION "mmbench [0-9.]+ \\(git ([0-9a-f]+(-dirty)?|unknown), MuJoCo 2\\.2\\.2\\)")
# no built or installed ELF file searches a relative folder (the current one) for libraries;
# installs, as plugin_route does: one at a time
add_test(NAME runpath COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/runpath_test.sh
                              ${CMAKE_BINARY_DIR})
set_tests_properties(runpath PROPERTIES TIMEOUT 300 RESOURCE_LOCK install)
# every shipped scenario and sweep file
file(GLOB_RECURSE MMBENCH_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
add_test(NAME mmbench_validate_scenarios COMMAND mmbench validate ${MMBENCH_SCENARIOS})

# every mutation of scripts/mutation_check.sh still applies: its text is in its file once
add_test(NAME mutation_list
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/mutation_check.sh --check-list)

# the figures of an ablation, the plots of a sweep and the figure of a run (scripts/plot_*.py);
# skipped without matplotlib. Debian's interpreter first: it is the one that scripts/setup.sh
# gives matplotlib
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME plot_ablation
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_ablation_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(plot_ablation PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME plot_sweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_sweep_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(plot_sweep PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME plot_tune_leaderboard
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_tune_leaderboard_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(plot_tune_leaderboard PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME plot_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_run_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(plot_run PROPERTIES SKIP_RETURN_CODE 77)
  # mmbench report of results/paper in headless Chromium; skipped without chromium
  add_test(NAME report_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/report_chromium_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(report_chromium PROPERTIES SKIP_RETURN_CODE 77)
  # mmbench view's screenshots, live and replayed, under Xvfb; skipped without xvfb-run
  add_test(NAME view_xvfb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/view_test.sh
                   $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  # Under the sanitizers, Mesa's GLX driver (loaded and unloaded by libGL) leaks blocks that
  # LeakSanitizer can name no module for, so no suppression matches them: leak checking is off
  # for this test (AddressSanitizer's other checks stay on; the off-screen renderer's leaks are
  # checked by the render tests)
  set_tests_properties(view_xvfb PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT
                       "LSAN_OPTIONS=detect_leaks=0")
endif()

# docs/cluster.md's Slurm job array and merge on a single-node Slurm that the test starts;
# skipped when not root or without slurm-wlm and munge
add_test(NAME slurm_job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_test.sh
                 $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# what a careless or hostile user gives mmbench (tests/adversarial/cases.py), two at a time
# (label long: not yet tried under the sanitizers, whose slower binary it would run 263 times)
add_test(NAME adversarial
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/adversarial/run_suite.py
                 --mmbench $<TARGET_FILE:mmbench> --source ${CMAKE_SOURCE_DIR}
                 --build ${CMAKE_BINARY_DIR} --jobs 2)
set_tests_properties(adversarial PROPERTIES TIMEOUT 900 PROCESSORS 2 LABELS long)

# fuzz targets of the input parsers, and the replay of their seeds and regressions
add_subdirectory(fuzz)

# the paper's table, claims and rigid-wall experiment regenerated in full (90 runs on every
# core) and compared with results/paper/
add_test(NAME paper_tables
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paper_tables_test.sh
                 $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(paper_tables PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE LABELS "paper;long")

# every committed results folder's findings hold on its own tables (mmbench check-claims)
add_test(NAME findings
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/findings_test.sh
                 $<TARGET_FILE_DIR:mmbench> ${CMAKE_SOURCE_DIR})

# the Python package (tests/python/, pytest): registered when the module is built and pytest is
# there (Debian: python3-pytest, python3-numpy, python3-pandas)
if(TARGET mmbench_python)
  execute_process(COMMAND /usr/bin/python3 -c "import pytest, numpy, pandas"
                  RESULT_VARIABLE MMBENCH_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(MMBENCH_PYTEST_MISSING)
    message(STATUS "pytest, numpy or pandas missing for /usr/bin/python3: no Python tests")
  else()
    # the README's Python route, literally, and the example notebook executed headless (50
    # runs; label long)
    add_test(NAME python_route
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/python_route_test.sh
                     ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_route PROPERTIES TIMEOUT 900 LABELS long SKIP_RETURN_CODE 77)
    foreach(name run ablation controller environment interrupt)
      add_test(NAME python_${name}
               COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
      set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MMBENCH_BINARY=$<TARGET_FILE:mmbench>;MMBENCH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
    endforeach()
  endif()
endif()
