# A project of its own that uses an installed groundhog through find_package.
cmake_minimum_required(VERSION 3.25)
project(groundhog_consumer LANGUAGES CXX)

find_package(groundhog 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE groundhog::io groundhog::sim_types)
