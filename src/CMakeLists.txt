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

groundhog_module(planning
  SOURCES planning/bump_obstacles.cpp planning/grid_planner.cpp planning/grid_search.cpp planning/learned_cost.cpp
          planning/path_follower.cpp planning/search_tiles.cpp planning/static_planes.cpp planning/taut_path.cpp
          planning/world_raster.cpp
  DEPS groundhog::conditioning groundhog::sim)

# libpng decodes PNG maps (PGM is read by io itself): only what a map can be, and no image library's many
# other decoders in every program that loads a scenario.
find_package(PNG REQUIRED)

groundhog_module(io
  SOURCES io/atomic_file.cpp io/map_server.cpp io/memory_file.cpp io/strict_yaml.cpp io/text_format.cpp
          io/trajectory_file.cpp
  DEPS groundhog::sim yaml-cpp
  PRIVATE_DEPS yaml-cpp PNG::PNG)

# Headless pictures: V-maps, learning curves, time-lapse videos. OpenCV stays private to it; see
# cmake/FindOpenCVHeadless.cmake for why not OpenCV's config.
find_package(OpenCVHeadless 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)

groundhog_module(render
  SOURCES render/canvas.cpp render/color_map.cpp render/image.cpp render/learning_curve.cpp render/png.cpp
          render/time_lapse_writer.cpp render/v_map.cpp render/view_transform.cpp
  DEPS groundhog::conditioning groundhog::sim
  PRIVATE_DEPS OpenCV::core OpenCV::imgproc OpenCV::imgcodecs OpenCV::videoio)

groundhog_module(mission
  SOURCES mission/weekday_runner.cpp
  DEPS groundhog::planning groundhog::sim groundhog::conditioning)

groundhog_module(scenario
  SOURCES scenario/scenario.cpp
  DEPS groundhog::mission
  PRIVATE_DEPS groundhog::io)

add_subdirectory(app)
