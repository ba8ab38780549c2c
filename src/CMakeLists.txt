configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/groundhog/core/version.h @ONLY)

groundhog_module(core
  SOURCES core/input_error.cpp core/occupancy_grid.cpp core/pose2.cpp core/week_time.cpp
  DEPS Eigen3::Eigen)

groundhog_module(conditioning
  SOURCES conditioning/conditioning_config.cpp conditioning/conditioning_unit.cpp conditioning/event.cpp
          conditioning/grid.cpp conditioning/memory.cpp conditioning/rescorla_wagner.cpp conditioning/update.cpp
  DEPS groundhog::core)

find_package(box2d 2.4 REQUIRED)

groundhog_module(sim
  SOURCES sim/diff_drive.cpp
  DEPS groundhog::conditioning box2d::box2d)

groundhog_module(io
  SOURCES io/atomic_file.cpp io/memory_file.cpp io/text_format.cpp
  DEPS groundhog::sim)

add_subdirectory(app)
