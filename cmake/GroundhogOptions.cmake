# Compile settings every groundhog target shares, applied with groundhog_target_defaults().

add_library(groundhog_build_flags INTERFACE)
# Same floating point from build to build: no fused multiply-add contraction.
target_compile_options(groundhog_build_flags INTERFACE -ffp-contract=off)
# ASan and UBSan; UBSan stops at the first report. float-cast-overflow (a double out of range converted to an
# integer) is part of clang's "undefined" but not of GCC's, so it is named to make both check the same.
if(GROUNDHOG_SANITIZE)
  target_compile_options(groundhog_build_flags INTERFACE
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
    -fno-omit-frame-pointer)
  target_link_options(groundhog_build_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
# The fuzzers' coverage feedback needs every groundhog library instrumented, not only the fuzz targets.
if(GROUNDHOG_BUILD_FUZZERS)
  target_compile_options(groundhog_build_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Warnings stay private to each target so that consumers of the library are not forced into them.
function(groundhog_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(GROUNDHOG_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12's -Wrestrict misfires on std::string copies once ASan instruments them (impossible sizes such as
  # 9223372036854775810 bytes in basic_string::_M_replace); the normal build keeps the warning.
  if(GROUNDHOG_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:groundhog_build_flags>)
endfunction()

# groundhog_module(NAME SOURCES ... DEPS ... PRIVATE_DEPS ...): one library a module, exported as groundhog::NAME.
function(groundhog_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target groundhog_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(groundhog::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME groundhog_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  groundhog_target_defaults(${target})
  set_property(GLOBAL APPEND PROPERTY GROUNDHOG_MODULES ${target})
endfunction()
