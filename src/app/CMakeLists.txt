find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(groundhog main.cpp render_command.cpp run_command.cpp run_outputs.cpp run_pictures.cpp)
target_link_libraries(groundhog PRIVATE groundhog::scenario groundhog::mission groundhog::render groundhog::io CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
groundhog_target_defaults(groundhog)
install(TARGETS groundhog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
