find_package(benchmark REQUIRED)

# groundhog_benchmark(NAME SOURCES ... DEPS ...)
function(groundhog_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GROUNDHOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  groundhog_target_defaults(${name})
endfunction()

groundhog_benchmark(conditioning_bench SOURCES conditioning_bench.cpp DEPS groundhog::conditioning benchmark::benchmark_main)
groundhog_benchmark(sim_bench SOURCES sim_bench.cpp DEPS groundhog::scenario)

# Boost.Graph's astar_search is the planner's yardstick: header-only; the component only checks it is installed.
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
groundhog_benchmark(planner_bench SOURCES planner_bench.cpp DEPS groundhog::planning groundhog::io Boost::headers)
