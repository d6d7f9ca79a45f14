cmake_minimum_required(VERSION 3.22)
project(mmbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# portable code generation only: results must match across machines of the same kind
add_compile_options(-Wall -Wextra -Wpedantic)

# -DMMBENCH_SANITIZE=ON: every target with AddressSanitizer (and LeakSanitizer) and
# UndefinedBehaviorSanitizer, any finding fatal. -DMMBENCH_FUZZ=ON (clang): the same, with
# libFuzzer's coverage, for the fuzz targets of tests/fuzz
option(MMBENCH_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(MMBENCH_FUZZ "build the fuzz targets with libFuzzer (clang)" OFF)
if(MMBENCH_SANITIZE OR MMBENCH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # Eigen under AddressSanitizer pads its heap blocks for alignment and frees them its own way,
  # while Debian's KDL (built without it) takes plain malloc: their shared Eigen functions would
  # then free each other's blocks wrongly (a bad free inside KDL's ChainIkSolverPos_LMA). The
  # sanitizer's malloc aligns to 16 bytes, as glibc's does, so Eigen may take it as it is.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(MMBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MMBENCH_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debian packages only (scripts/setup.sh installs them)
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math's distributions (header-only)
find_package(PkgConfig REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)  # mmbench tune's searches

# version string with the git commit ("-dirty" with uncommitted changes), baked in at configure
# time; a commit or a checkout re-runs the configuration
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE MMBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT MMBENCH_GIT_COMMIT)
  set(MMBENCH_GIT_COMMIT unknown)
endif()
execute_process(COMMAND git rev-parse --absolute-git-dir
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE MMBENCH_GIT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(MMBENCH_GIT_DIR)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${MMBENCH_GIT_DIR}/HEAD ${MMBENCH_GIT_DIR}/index)
endif()
configure_file(src/version.h.in ${CMAKE_BINARY_DIR}/generated/version.h @ONLY)

include(GNUInstallDirs)
# RUNPATHs hold absolute folders and $ORIGIN only. CMake's own editor of RUNPATHs at install pads
# the build tree's with empty entries, which the loader reads as the current folder (a library
# planted there would load into mmbench): an install relinks instead (Makefiles; install(CODE)
# below builds the relinked files for cmake --install)
if(CMAKE_GENERATOR MATCHES "Makefiles")
  set(CMAKE_NO_BUILTIN_CHRPATH ON)
else()
  message(WARNING "${CMAKE_GENERATOR}: the build tree's RUNPATHs end in an empty entry (the "
                  "current folder); use a Makefiles generator")
endif()
# where an installed mmbench keeps models/ and scenarios/, relative to its library
set(MMBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/mmbench)
file(RELATIVE_PATH MMBENCH_DATA_FROM_LIB /${CMAKE_INSTALL_LIBDIR} /${MMBENCH_INSTALL_DATADIR})

# the core library: every stage of the pipeline, linked by the executable, the tests and the
# controller plug-ins (shared: a plug-in uses the very library the executable loaded)
add_library(mmbench_core SHARED
  src/config/data_dir.cc
  src/config/fields.cc
  src/config/param_sections.cc
  src/config/problems.cc
  src/config/yaml_reader.cc
  src/config/yaml_writer.cc
  src/config/overrides.cc
  src/config/fragment.cc
  src/config/safe_name.cc
  src/config/hash.cc
  src/config/read_file.cc
  src/config/json_text.cc
  src/scenario/load.cc
  src/scenario/run_overrides.cc
  src/scenario/provenance.cc
  src/model/urdf_parse.cc
  src/model/urdf_chain.cc
  src/model/kdl_at_pose.cc
  src/model/nominal_model.cc
  src/model/base_reaction.cc
  src/model/coupling.cc
  src/scene/compiled_scenes.cc
  src/scene/scene.cc
  src/scene/suspension_joints.cc
  src/sensors/error_channel.cc
  src/sensors/ft_model.cc
  src/sensors/imu_model.cc
  src/sim/plant_io.cc
  src/sim/base_command.cc
  src/sim/task_reference.cc
  src/sim/wall_contact.cc
  src/sim/floor_input.cc
  src/sim/episode.cc
  src/sim/stop_request.cc
  src/sim/time_limit.cc
  src/sim/run_scenario.cc
  src/record/timeseries.cc
  src/record/output_dir.cc
  src/record/write_file.cc
  src/metrics/metrics.cc
  src/stats/distributions.cc
  src/batch/batch.cc
  src/batch/ablation.cc
  src/batch/run_folder.cc
  src/batch/table.cc
  src/batch/paired.cc
  src/batch/claims.cc
  src/batch/findings.cc
  src/batch/sweep.cc
  src/batch/sweep_table.cc
  src/tune/search_space.cc
  src/tune/objective.cc
  src/tune/tune.cc
  src/studies/coupling_validation.cc
  src/studies/plant_coupling.cc
  src/robot_import/urdf_tree.cc
  src/robot_import/urdf_values.cc
  src/robot_import/mesh_convert.cc
  src/robot_import/xml_util.cc
  src/robot_import/rigid_body.cc
  src/robot_import/mjcf_writer.cc
  src/robot_import/link_geoms.cc
  src/robot_import/nominal_urdf.cc
  src/robot_import/mount_search.cc
  src/robot_import/pose_solver.cc
  src/robot_import/reference_path.cc
  src/robot_import/task_layout.cc
  src/robot_import/task_limits.cc
  src/robot_import/hand_reach.cc
  src/robot_import/fitted_gains.cc
  src/robot_import/import.cc
  src/robot_import/visuals_onto.cc
  controllers/joint_pd_hold.cc
  controllers/registry.cc
  controllers/osc_hybrid.cc
  controllers/task_impedance.cc
  controllers/task_space.cc
  controllers/admittance.cc
  controllers/parallel_force_position.cc
  controllers/task_control_params.cc
  controllers/filters.cc
)
target_include_directories(mmbench_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmbench>)
# an installed mmbench::core passes on what the installed headers include: Eigen and KDL
target_link_libraries(mmbench_core
  PUBLIC Eigen3::Eigen PkgConfig::KDL
         $<BUILD_INTERFACE:mujoco::mujoco> $<BUILD_INTERFACE:PkgConfig::URDFDOM>
         $<BUILD_INTERFACE:PkgConfig::YAMLCPP> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
         $<BUILD_INTERFACE:PkgConfig::ASSIMP> $<BUILD_INTERFACE:PkgConfig::TINYXML2>
  PRIVATE ${CMAKE_DL_LIBS} meshoptimizer::meshoptimizer Boost::headers PkgConfig::NLOPT)
target_compile_definitions(mmbench_core
  PUBLIC $<BUILD_INTERFACE:MMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}">
  PRIVATE MMBENCH_DATA_FROM_LIB="${MMBENCH_DATA_FROM_LIB}")
# calls within the library bind within it, as they would in a static one
target_compile_options(mmbench_core PRIVATE -fno-semantic-interposition)
set_target_properties(mmbench_core PROPERTIES OUTPUT_NAME mmbench EXPORT_NAME core
                                              VERSION ${PROJECT_VERSION} SOVERSION 0)

# reports: one self-contained HTML page of an output folder; the top layer, which only the command
# line includes
add_library(mmbench_report
  src/report/html.cc
  src/report/markdown.cc
  src/report/folder.cc
  src/report/parts.cc
  src/report/figure_order.cc
  src/report/report.cc
)
target_link_libraries(mmbench_report PUBLIC mmbench_core)

# off-screen rendering (OSMesa, no display or GPU): frames, video and composite of a run
add_library(mmbench_render
  src/render/offscreen_context.cc
  src/render/scene_setup.cc
  src/render/frame_renderer.cc
  src/render/picture_model.cc
  src/render/png_writer.cc
  src/render/png_reader.cc
  src/render/frame_grid.cc
  src/render/overlay.cc
  src/render/nice_axis.cc
  src/render/force_plot.cc
  src/render/task_arrows.cc
  src/render/frame_capture.cc
  src/render/composite.cc
  src/render/video.cc
  src/render/render_session.cc
)
target_link_libraries(mmbench_render
  PUBLIC mmbench_core PkgConfig::OSMESA
  PRIVATE PkgConfig::LIBPNG)

# the viewer: a window with its own GL context (GLFW, which loads libGL). MuJoCo loads its GL
# functions from the context current at mjr_makeContext, process-wide: OSMesa and libGL share
# the binary without clashing, but a process draws in one kind of context at a time (each
# command draws in one)
add_library(mmbench_view
  src/view/window.cc
  src/view/window_scene.cc
  src/view/controls.cc
  src/view/live_playback.cc
  src/view/replay_playback.cc
  src/view/viewer.cc
)
target_link_libraries(mmbench_view PUBLIC mmbench_render PRIVATE PkgConfig::GLFW)

add_executable(mmbench
  src/cli/main.cc
  src/cli/cmd_run.cc
  src/cli/cmd_render.cc
  src/cli/render_options.cc
  src/cli/cmd_validate.cc
  src/cli/cmd_ablation.cc
  src/cli/ablation_render.cc
  src/cli/cmd_check_claims.cc
  src/cli/cmd_coupling.cc
  src/cli/cmd_sweep.cc
  src/cli/cmd_import_urdf.cc
  src/cli/cmd_report.cc
  src/cli/cmd_view.cc
  src/cli/cmd_tune.cc
  src/cli/option_checks.cc
)
target_link_libraries(mmbench PRIVATE mmbench_core mmbench_render mmbench_view mmbench_report
                                      CLI11::CLI11)
target_include_directories(mmbench PRIVATE src)
set_target_properties(mmbench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# the Python package mmbench (src/python/, docs/python.md): build/python/mmbench/, importable
# with PYTHONPATH=build/python; the module links the very libmmbench.so the plug-ins use
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(pybind11 CONFIG QUIET)
if(MMBENCH_SANITIZE OR MMBENCH_FUZZ)
  # Debian's interpreter is not built with the sanitizers, whose runtime must load first
  message(STATUS "sanitized build: the Python module is not built")
elseif(pybind11_FOUND)
  pybind11_add_module(mmbench_python MODULE NO_EXTRAS
    src/python/module.cc src/python/py_controller.cc src/python/dynamic_section.cc
    src/python/environment.cc src/python/run_result.cc src/python/interrupt.cc
    src/python/controller_watchdog.cc)
  target_link_libraries(mmbench_python PRIVATE mmbench_core)
  set(MMBENCH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/mmbench)
  set_target_properties(mmbench_python PROPERTIES OUTPUT_NAME _mmbench
                        LIBRARY_OUTPUT_DIRECTORY ${MMBENCH_PYTHON_DIR}
                        INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
  configure_file(src/python/__init__.py ${MMBENCH_PYTHON_DIR}/__init__.py COPYONLY)
else()
  message(STATUS "pybind11 not found (Debian: python3-pybind11): the Python module is not built")
endif()

# cmake --install refuses a prefix inside the source tree (its bin/, lib/, share/ would mix into
# the clone); this rule runs first
install(CODE "
  get_filename_component(mmbench_prefix \"\${CMAKE_INSTALL_PREFIX}\" REALPATH)
  get_filename_component(mmbench_source \"${CMAKE_SOURCE_DIR}\" REALPATH)
  string(FIND \"\${mmbench_prefix}/\" \"\${mmbench_source}/\" mmbench_at)
  if(mmbench_at EQUAL 0)
    message(FATAL_ERROR \"the install prefix \${mmbench_prefix} is inside the source tree \"
                        \"\${mmbench_source}: choose one outside it\")
  endif()")
# cmake --install: the files relinked with their installed RUNPATHs first
if(CMAKE_NO_BUILTIN_CHRPATH)
  install(CODE "execute_process(COMMAND \"\${CMAKE_COMMAND}\" --build \"${CMAKE_BINARY_DIR}\"
                                --target preinstall COMMAND_ERROR_IS_FATAL ANY)")
endif()
# cmake --install: the executable, the library, the headers a controller plug-in includes,
# models/ and scenarios/, and find_package(mmbench) (cmake/mmbenchConfig.cmake.in)
install(TARGETS mmbench mmbench_core EXPORT mmbenchTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(header config/fields.h config/param_visitor.h config/param_sections.h
               model/nominal_model.h model/coupling.h)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mmbench/${folder})
endforeach()
install(FILES controllers/controller.h controllers/plugin.h controllers/tuning_space.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mmbench/controllers)
install(DIRECTORY models scenarios DESTINATION ${MMBENCH_INSTALL_DATADIR})
# the Python package: PREFIX/lib/python3/dist-packages/mmbench (Debian's path for /usr/bin/python3)
if(TARGET mmbench_python)
  set(MMBENCH_PYTHON_INSTALL_DIR lib/python3/dist-packages/mmbench)
  install(TARGETS mmbench_python LIBRARY DESTINATION ${MMBENCH_PYTHON_INSTALL_DIR})
  install(FILES src/python/__init__.py DESTINATION ${MMBENCH_PYTHON_INSTALL_DIR})
endif()
include(CMakePackageConfigHelpers)
set(MMBENCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mmbench)
install(EXPORT mmbenchTargets NAMESPACE mmbench:: DESTINATION ${MMBENCH_CMAKE_DIR})
configure_package_config_file(cmake/mmbenchConfig.cmake.in
  ${CMAKE_BINARY_DIR}/mmbenchConfig.cmake INSTALL_DESTINATION ${MMBENCH_CMAKE_DIR}
  PATH_VARS MMBENCH_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mmbenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mmbenchConfig.cmake ${CMAKE_BINARY_DIR}/mmbenchConfigVersion.cmake
        DESTINATION ${MMBENCH_CMAKE_DIR})

# the tests, the benchmarks and the fuzz targets; -DBUILD_TESTING=OFF builds the program, its
# library and the Python module only
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)

  # benchmarks: timings are measured here, never asserted in tests
  add_executable(controller_update benchmarks/controller_update.cc)
  target_link_libraries(controller_update PRIVATE mmbench_core)
  add_executable(speed benchmarks/speed.cc)
  target_link_libraries(speed PRIVATE mmbench_core)
  add_executable(render_speed benchmarks/render_speed.cc)
  target_link_libraries(render_speed PRIVATE mmbench_render)
  target_compile_definitions(render_speed PRIVATE MMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(sweep_scale benchmarks/sweep_scale.cc)
  target_link_libraries(sweep_scale PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(sweep_scale PRIVATE MMBENCH_BINARY="$<TARGET_FILE:mmbench>"
                                                 MMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(sweep_scale mmbench)
  set_target_properties(controller_update speed render_speed sweep_scale PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()
