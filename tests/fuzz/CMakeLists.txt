# libFuzzer targets for the loaders of everything a user hands groundhog: scenarios, memories, map images and
# pedestrian recordings. Built with clang only (GROUNDHOG_BUILD_FUZZERS); tools/fuzz.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GROUNDHOG_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
endif()

add_library(groundhog_fuzz_entries STATIC fuzz_entries.cpp)
target_link_libraries(groundhog_fuzz_entries PUBLIC groundhog::scenario groundhog::io)
groundhog_target_defaults(groundhog_fuzz_entries)

# groundhog_fuzzer(NAME): NAME_fuzzer.cpp built as the program fuzz_NAME.
function(groundhog_fuzzer name)
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE groundhog_fuzz_entries)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  groundhog_target_defaults(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

add_custom_target(fuzzers)
groundhog_fuzzer(scenario)
groundhog_fuzzer(override)
groundhog_fuzzer(memory)
groundhog_fuzzer(map_image)
groundhog_fuzzer(trajectory)
# Relative paths in fuzzed scenarios resolve beside the invalid scenarios, where small maps and recordings are.
target_compile_definitions(fuzz_scenario
  PRIVATE GROUNDHOG_FUZZ_ANCHOR="${PROJECT_SOURCE_DIR}/tests/data/invalid/fuzz_input.yaml")
target_compile_definitions(fuzz_override
  PRIVATE GROUNDHOG_FUZZ_ANCHOR="${PROJECT_SOURCE_DIR}/tests/data/invalid/fuzz_input.yaml")
