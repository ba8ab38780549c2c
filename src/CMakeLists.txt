configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/groundhog/core/version.h @ONLY)

groundhog_module(core
  SOURCES core/config_problem.cpp core/geometry.cpp core/input_error.cpp core/occupancy_grid.cpp core/pose2.cpp
          core/week_time.cpp core/calendar_window.cpp
  DEPS Eigen3::Eigen)

groundhog_module(conditioning
  SOURCES conditioning/cell_table.cpp conditioning/compound_model.cpp conditioning/conditioning_config.cpp
          conditioning/conditioning_unit.cpp conditioning/cost_map.cpp conditioning/decay_model.cpp conditioning/event.cpp
          conditioning/frequency_model.cpp conditioning/grid.cpp conditioning/ground_truth.cpp
          conditioning/learning_config.cpp conditioning/learning_model.cpp conditioning/memory.cpp
          conditioning/models.cpp conditioning/oracle_model.cpp conditioning/pearce_hall_model.cpp
          conditioning/rescorla_wagner.cpp conditioning/rescorla_wagner_model.cpp conditioning/update.cpp
  DEPS groundhog::core)

# Summaries and tests over seeds for comparing learning models: plain numbers, no files or pictures.
groundhog_module(eval
  SOURCES eval/statistics.cpp
  DEPS groundhog::core)

# The world's plain data, apart from the engine: configs, the states a front end reads, drive commands. Its
# headers sit in include/groundhog/sim/ beside the engine's; it links no Box2D.
groundhog_module(sim_types
  SOURCES sim/crowd_config.cpp sim/world_config.cpp
  DEPS groundhog::core)

find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)

# Whatever links Box2D, directly or through groundhog::sim, carries INTERFACE_GROUNDHOG_BOX2D ON: a target
# whose GROUNDHOG_BOX2D is OFF then fails CMake's generate step ("does not match the
# INTERFACE_GROUNDHOG_BOX2D property requirement of dependency box2d::box2d").
set_property(TARGET box2d::box2d APPEND PROPERTY COMPATIBLE_INTERFACE_BOOL GROUNDHOG_BOX2D)
set_property(TARGET box2d::box2d PROPERTY INTERFACE_GROUNDHOG_BOX2D ON)

groundhog_module(sim
  SOURCES sim/crowd.cpp sim/depth_fan.cpp sim/diff_drive.cpp sim/interpreter.cpp sim/map_fixtures.cpp
          sim/map_rects.cpp sim/odometry.cpp sim/people.cpp sim/reflexes.cpp sim/simulation.cpp
          sim/static_geometry.cpp sim/world.cpp
  DEPS groundhog::sim_types groundhog::conditioning box2d::box2d)

groundhog_module(planning
  SOURCES planning/bump_obstacles.cpp planning/grid_planner.cpp planning/grid_search.cpp planning/learned_cost.cpp
          planning/path_follower.cpp planning/search_tiles.cpp planning/static_planes.cpp planning/taut_path.cpp
          planning/world_raster.cpp
  DEPS groundhog::conditioning groundhog::sim_types)

# libpng decodes PNG maps (PGM is read by io itself): only what a map can be, and no image library's many
# other decoders in every program that loads a scenario.
find_package(PNG REQUIRED)

groundhog_module(io
  SOURCES io/atomic_file.cpp io/compound_format.cpp io/days_file.cpp io/decay_formats.cpp io/frequency_formats.cpp
          io/map_server.cpp io/memory_file.cpp io/model_file.cpp io/model_formats.cpp io/pearce_hall_format.cpp
          io/strict_yaml.cpp io/text_format.cpp
          io/text_reader.cpp io/trajectory_file.cpp
  DEPS groundhog::conditioning groundhog::sim_types yaml-cpp
  PRIVATE_DEPS yaml-cpp PNG::PNG)

# Headless pictures: V-maps, learning curves, time-lapse videos. OpenCV stays private to it; see
# cmake/FindOpenCVHeadless.cmake for why not OpenCV's config.
find_package(OpenCVHeadless 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)

groundhog_module(render
  SOURCES render/canvas.cpp render/color_map.cpp render/comparison_chart.cpp render/image.cpp
          render/learning_curve.cpp render/png.cpp
          render/time_lapse_writer.cpp render/v_map.cpp render/view_transform.cpp
  DEPS groundhog::conditioning groundhog::sim_types
  PRIVATE_DEPS OpenCV::core OpenCV::imgproc OpenCV::imgcodecs OpenCV::videoio)

groundhog_module(mission
  SOURCES mission/calendar_truth.cpp mission/dock_watch.cpp mission/evaluation.cpp mission/hour_recorder.cpp mission/navigator.cpp mission/run_config.cpp
          mission/trip_watch.cpp
          mission/weekday_runner.cpp
  DEPS groundhog::planning groundhog::sim groundhog::conditioning)

groundhog_module(scenario
  SOURCES scenario/origins.cpp scenario/reader.cpp scenario/reader_world.cpp scenario/scenario.cpp
  DEPS groundhog::mission
  PRIVATE_DEPS groundhog::io)

# The file formats, the pictures, the statistics and the planner work on plain data, never on the engine.
set_target_properties(groundhog_sim_types groundhog_planning groundhog_io groundhog_render groundhog_eval
                      PROPERTIES GROUNDHOG_BOX2D OFF)

add_subdirectory(app)
