find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# Scratch files go into this build tree, not a shared /tmp: test runs of other trees cannot collide.
set(GROUNDHOG_TEST_TMPDIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${GROUNDHOG_TEST_TMPDIR}")

# groundhog_test(NAME SOURCES ... DEPS ...): one test executable a module, its cases registered with CTest.
function(groundhog_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE GROUNDHOG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  groundhog_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "TEST_TMPDIR=${GROUNDHOG_TEST_TMPDIR}")
endfunction()

groundhog_test(core_test
  SOURCES core/week_time_test.cpp core/calendar_window_test.cpp core/pose2_test.cpp core/geometry_test.cpp
          core/input_error_test.cpp
  DEPS groundhog::core)

groundhog_test(conditioning_test
  SOURCES conditioning/rescorla_wagner_test.cpp conditioning/grid_test.cpp conditioning/memory_test.cpp
          conditioning/cell_table_test.cpp conditioning/compound_model_test.cpp
          conditioning/conditioning_unit_test.cpp conditioning/conditioning_config_test.cpp
          conditioning/pass_timing_test.cpp conditioning/ground_truth_test.cpp
          conditioning/decay_model_test.cpp conditioning/frequency_model_test.cpp conditioning/model_limits_test.cpp
          conditioning/pearce_hall_model_test.cpp
  DEPS groundhog::conditioning)

# map_server_test merges the depot's blocked cells with sim's merge_blocked_cells.
groundhog_test(io_test
  SOURCES io/memory_file_test.cpp io/model_file_test.cpp io/model_formats_test.cpp io/associative_formats_test.cpp
          io/atomic_file_test.cpp io/days_file_test.cpp io/text_format_test.cpp io/trajectory_file_test.cpp
          io/map_server_test.cpp io/strict_yaml_test.cpp
  DEPS groundhog::io groundhog::sim)

groundhog_test(sim_test
  SOURCES sim/crowd_test.cpp sim/static_geometry_test.cpp sim/world_test.cpp sim/interpreter_test.cpp
          sim/reflexes_test.cpp sim/diff_drive_test.cpp sim/simulation_test.cpp sim/map_fan_test.cpp
          sim/map_fixtures_test.cpp
  DEPS groundhog::sim groundhog::io)

# path_follower_test drives the follower's commands through sim's DiffDrive.
groundhog_test(planning_test
  SOURCES planning/bump_obstacles_test.cpp planning/grid_planner_test.cpp planning/grid_search_test.cpp
          planning/learned_cost_test.cpp planning/path_follower_test.cpp planning/static_planes_test.cpp
          planning/taut_path_test.cpp planning/world_raster_test.cpp
  DEPS groundhog::planning groundhog::sim)


# io, planning, render and eval call nothing of groundhog::sim: every object of each links with its own
# declared dependencies alone, objects no test pulls in too. (src/CMakeLists.txt keeps Box2D out of those.)
foreach(module io planning render eval)
  add_executable(plain_${module}_link architecture/plain_module_main.cpp)
  target_link_libraries(plain_${module}_link PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,groundhog::${module}>")
  groundhog_target_defaults(plain_${module}_link)
endforeach()

# The installed package works for a project of its own: install into a scratch prefix, then build a consumer.
# With the Python module, the installed package imports from where it was installed.
set(python_check)
if(GROUNDHOG_BUILD_PYTHON)
  set(python_check -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${GROUNDHOG_PYTHON_INSTALL_DIR})
endif()
add_test(NAME cmake_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_consumer ${python_check}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer/check.cmake)
set_tests_properties(cmake_consumer PROPERTIES LABELS install)

groundhog_test(scenario_test
  SOURCES scenario/scenario_test.cpp
  DEPS groundhog::scenario)

groundhog_test(eval_test
  SOURCES eval/statistics_test.cpp
  DEPS groundhog::eval)

groundhog_test(render_test
  SOURCES render/render_test.cpp render/comparison_chart_test.cpp
  DEPS groundhog::render)

groundhog_test(mission_test
  SOURCES mission/calendar_truth_test.cpp mission/evaluation_test.cpp mission/hour_recorder_test.cpp mission/navigator_test.cpp
          mission/trip_watch_test.cpp mission/weekday_runner_test.cpp
  DEPS groundhog::mission groundhog::scenario)

groundhog_test(app_test
  SOURCES app/cli_test.cpp app/export_test.cpp app/trace_test.cpp app/trajectory_test.cpp app/preview_test.cpp
          app/report_test.cpp app/report_html_test.cpp
  DEPS groundhog_app groundhog::core groundhog::io nlohmann_json::nlohmann_json)
target_compile_definitions(app_test PRIVATE GROUNDHOG_BINARY="$<TARGET_FILE:groundhog>")
add_dependencies(app_test groundhog)

# groundhog compare, sweep and aggregate through the binary: whole comparisons of short runs (label: compare).
groundhog_test(compare_test
  SOURCES app/compare_test.cpp app/sweep_test.cpp
  DEPS groundhog::core nlohmann_json::nlohmann_json
  LABELS compare)
target_compile_definitions(compare_test PRIVATE GROUNDHOG_BINARY="$<TARGET_FILE:groundhog>")
add_dependencies(compare_test groundhog)

# A run's report.html in headless Chromium (label: browser; skipped without a Chromium unless CI=true).
groundhog_test(browser_test
  SOURCES browser/chromium.cpp browser/report_browser_test.cpp
  DEPS groundhog::core nlohmann_json::nlohmann_json
  LABELS browser)
target_compile_definitions(browser_test PRIVATE GROUNDHOG_BINARY="$<TARGET_FILE:groundhog>")
add_dependencies(browser_test groundhog)

# A sweep run by a one-node Slurm cluster on this machine (label: slurm; exit 77, skipped, without Slurm
# unless CI=true). Alone: it starts daemons and fills both cores.
add_test(NAME slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:groundhog> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 900)

# The experiments of the thesis and the office week, checked from their outputs (label: regression).
add_executable(regression_test regression/regression_test.cpp regression/comparison_docs_test.cpp)
target_link_libraries(regression_test PRIVATE GTest::gtest_main GTest::gmock groundhog::conditioning)
target_include_directories(regression_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(regression_test PRIVATE GROUNDHOG_BINARY="$<TARGET_FILE:groundhog>"
                                                   GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   GROUNDHOG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
groundhog_target_defaults(regression_test)
add_dependencies(regression_test groundhog)
gtest_discover_tests(regression_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS regression TIMEOUT 600 ENVIRONMENT "TEST_TMPDIR=${GROUNDHOG_TEST_TMPDIR}")

# Reliability: repeatable runs, crash-safe saving, bad input through the binary, the fuzz corpora.
groundhog_test(reliability_test
  SOURCES reliability/determinism_test.cpp reliability/crash_safety_test.cpp reliability/bad_input_test.cpp
          reliability/run_folder_test.cpp reliability/models_test.cpp
          reliability/fuzz_regression_test.cpp reliability/groundhog_process.cpp fuzz/fuzz_entries.cpp
  DEPS groundhog::mission groundhog::scenario groundhog::io nlohmann_json::nlohmann_json
  LABELS reliability)
target_compile_definitions(reliability_test PRIVATE GROUNDHOG_BINARY="$<TARGET_FILE:groundhog>")
add_dependencies(reliability_test groundhog)

# The soak (tools/soak.sh): weeks of the office under invariant checks; built always, run by hand, not by CTest.
add_executable(groundhog_soak reliability/soak_main.cpp)
target_link_libraries(groundhog_soak PRIVATE groundhog::mission groundhog::scenario)
target_compile_definitions(groundhog_soak PRIVATE GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
groundhog_target_defaults(groundhog_soak)
