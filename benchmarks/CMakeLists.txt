find_package(benchmark REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(OpenCVHeadless 4 REQUIRED COMPONENTS core imgproc imgcodecs)

# groundhog_benchmark(NAME SOURCES ... DEPS ...)
function(groundhog_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  groundhog_target_defaults(${name})
endfunction()

# What the benchmark programs share: measuring helpers, the scenes, the mission-like drive loop and its
# bare-Box2D twin.
add_library(groundhog_bench_support STATIC bench_util.cpp bench_scenes.cpp comparison.cpp
                                            drive_loop.cpp)
target_link_libraries(groundhog_bench_support PUBLIC groundhog::scenario groundhog::mission PRIVATE box2d::box2d)
target_compile_definitions(groundhog_bench_support PRIVATE GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
groundhog_target_defaults(groundhog_bench_support)

groundhog_benchmark(conditioning_bench SOURCES conditioning_bench.cpp DEPS groundhog::conditioning groundhog_bench_support)
groundhog_benchmark(sim_bench SOURCES sim_bench.cpp DEPS groundhog_bench_support)

# Boost.Graph's astar_search is the planner's yardstick: header-only; the component only checks it is installed.
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
groundhog_benchmark(planner_bench SOURCES planner_bench.cpp DEPS groundhog::planning groundhog::io groundhog_bench_support
                    Boost::headers)
groundhog_benchmark(weekday_bench SOURCES weekday_bench.cpp DEPS groundhog_bench_support)
groundhog_benchmark(scaling_bench SOURCES scaling_bench.cpp DEPS groundhog_bench_support)

# Draws the scaling CSVs as the PNG plots of docs/benchmarks/.
add_executable(bench_plot bench_plot.cpp)
target_link_libraries(bench_plot PRIVATE OpenCV::core OpenCV::imgproc OpenCV::imgcodecs)
groundhog_target_defaults(bench_plot)

# Every benchmark program, for tools/bench.sh to build in one go (the tool and the tests are not needed).
add_custom_target(groundhog_benchmarks)
add_dependencies(groundhog_benchmarks conditioning_bench planner_bench sim_bench weekday_bench scaling_bench bench_plot)

# planner_ab: this tree's planner against another's, in one program (see planner_ab.cpp and
# tools/planner-ab.sh). GROUNDHOG_AB_BASE is a directory holding the other tree's src/ and include/. Each
# side is the planner's sources and those they build on, compiled with the namespace renamed.
set(GROUNDHOG_AB_BASE "" CACHE PATH "Sources of the tree planner_ab compares this one with")
if(GROUNDHOG_AB_BASE)
  function(groundhog_ab_side side root)
    file(GLOB sources ${root}/src/core/*.cpp ${root}/src/conditioning/*.cpp ${root}/src/planning/*.cpp)
    add_library(planner_ab_${side} STATIC ${sources} ${root}/src/sim/crowd_config.cpp
                                          ${root}/src/sim/world_config.cpp planner_ab_side.cpp)
    target_include_directories(planner_ab_${side} PRIVATE ${root}/include ${root}/src
                                                          ${PROJECT_BINARY_DIR}/include)
    target_compile_definitions(planner_ab_${side} PRIVATE groundhog=groundhog_ab_${side}
                                                          GROUNDHOG_AB_SIDE=${side})
    target_link_libraries(planner_ab_${side} PRIVATE Eigen3::Eigen)
    groundhog_target_defaults(planner_ab_${side})
  endfunction()
  groundhog_ab_side(base ${GROUNDHOG_AB_BASE})
  groundhog_ab_side(tree ${PROJECT_SOURCE_DIR})
  add_executable(planner_ab planner_ab.cpp bench_util.cpp)
  target_link_libraries(planner_ab PRIVATE planner_ab_base planner_ab_tree)
  target_compile_definitions(planner_ab PRIVATE GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  groundhog_target_defaults(planner_ab)
endif()
