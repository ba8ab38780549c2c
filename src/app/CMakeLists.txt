find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The commit the binary was built from, for summary.json; checked at every build.
set(commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.h)
add_custom_target(groundhog_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${commit_header}
  COMMENT "" VERBATIM)

# Everything of the command but its entry point: the command-line tool and the Python module share it.
add_library(groundhog_app STATIC compare_command.cpp compare_file.cpp compare_table.cpp evaluation_files.cpp export_command.cpp trace_command.cpp
                                 map_report.cpp render_command.cpp run_batch.cpp run_command.cpp run_folder.cpp
                                 report_html.cpp run_outputs.cpp run_pictures.cpp run_report.cpp run_report_script.cpp slurm_script.cpp sweep_command.cpp)
add_dependencies(groundhog_app groundhog_build_commit)
target_include_directories(groundhog_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                         PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(groundhog_app PUBLIC groundhog::scenario groundhog::mission groundhog::render groundhog::eval
                                           groundhog::io nlohmann_json::nlohmann_json)
groundhog_target_defaults(groundhog_app)

add_executable(groundhog main.cpp)
target_link_libraries(groundhog PRIVATE groundhog_app CLI11::CLI11)
groundhog_target_defaults(groundhog)
install(TARGETS groundhog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
