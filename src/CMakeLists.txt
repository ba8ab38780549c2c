configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/groundhog/core/version.h @ONLY)

groundhog_module(core
  SOURCES core/input_error.cpp core/occupancy_grid.cpp core/pose2.cpp core/week_time.cpp
  DEPS Eigen3::Eigen)

groundhog_module(conditioning
  SOURCES conditioning/conditioning_config.cpp conditioning/conditioning_unit.cpp conditioning/event.cpp
          conditioning/grid.cpp conditioning/memory.cpp conditioning/rescorla_wagner.cpp conditioning/update.cpp
  DEPS groundhog::core)

find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)

groundhog_module(sim
  SOURCES sim/crowd.cpp sim/diff_drive.cpp sim/interpreter.cpp sim/odometry.cpp sim/reflexes.cpp sim/simulation.cpp sim/static_geometry.cpp sim/world.cpp
  DEPS groundhog::conditioning box2d::box2d)

# OpenCV decodes map images other than PGM; see cmake/FindOpenCVHeadless.cmake for why not OpenCV's config.
find_package(OpenCVHeadless 4 REQUIRED COMPONENTS core imgcodecs)

groundhog_module(io
  SOURCES io/atomic_file.cpp io/map_server.cpp io/memory_file.cpp io/strict_yaml.cpp io/text_format.cpp
          io/trajectory_file.cpp
  DEPS groundhog::sim yaml-cpp
  PRIVATE_DEPS yaml-cpp OpenCV::core OpenCV::imgcodecs)

groundhog_module(scenario
  SOURCES scenario/scenario.cpp
  DEPS groundhog::sim
  PRIVATE_DEPS groundhog::io)

add_subdirectory(app)
