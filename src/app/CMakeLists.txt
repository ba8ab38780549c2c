find_package(CLI11 REQUIRED)

add_executable(groundhog main.cpp demo.cpp)
target_link_libraries(groundhog PRIVATE groundhog::scenario groundhog::io CLI11::CLI11)
groundhog_target_defaults(groundhog)
install(TARGETS groundhog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
