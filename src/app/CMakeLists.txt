find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The commit the binary was built from, for summary.json; checked at every build.
set(commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.h)
add_custom_target(groundhog_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${commit_header}
  COMMENT "" VERBATIM)

add_executable(groundhog main.cpp compare_command.cpp compare_file.cpp compare_table.cpp evaluation_files.cpp map_report.cpp render_command.cpp run_command.cpp run_folder.cpp run_outputs.cpp run_batch.cpp run_pictures.cpp sweep_command.cpp slurm_script.cpp)
add_dependencies(groundhog groundhog_build_commit)
target_include_directories(groundhog PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(groundhog PRIVATE groundhog::scenario groundhog::mission groundhog::render groundhog::eval groundhog::io CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
groundhog_target_defaults(groundhog)
install(TARGETS groundhog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
