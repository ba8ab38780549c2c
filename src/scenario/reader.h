#pragma once

#include <filesystem>

#include <groundhog/io/strict_yaml.h>
#include <groundhog/scenario/scenario.h>

#include "origins.h"

namespace groundhog::scenario::detail {

/// A weekday by its name, Mon..Fri.
Weekday read_weekday(const io::StrictNode& node);

/// Maps a scenario's YAML onto the modules' configs, noting where each value came from; the modules'
/// find_problem then check them, and a problem is told at the line it came from. Beyond types, the reader
/// checks only what its own notation means (weekday names, 1-based days, time of day, a pose's heading) and
/// what it needs to compute a value (the conditioning grid from the world's bounds).
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)), folder_(file_.parent_path()) {}

  Scenario read(const io::StrictNode& root);

 private:
  std::filesystem::path resolve(const io::StrictNode& node) const;

  // Sections, each filling its part of the scenario in place, so that the noted addresses stay valid.
  void read_run(const io::StrictNode& node, mission::RunConfig& run);
  void read_world(const io::StrictNode& node, sim::WorldConfig& world);
  void read_convex(const io::StrictNode& node, sim::ConvexObstacle& obstacle);
  void read_box(const io::StrictNode& node, sim::BoxConfig& box);
  void read_window(const io::StrictNode& node, CalendarWindow& window);
  void read_flow(const io::StrictNode& node, sim::CrowdFlowConfig& flow);
  void read_replay(const io::StrictNode& node, sim::CrowdReplayConfig& replay);
  void read_robot(const io::StrictNode& node, sim::RobotConfig& robot);
  void read_sensors(const io::StrictNode& node, sim::RobotConfig& robot);
  void read_interpreter(const io::StrictNode& node, sim::InterpreterConfig& c);
  void read_reflexes(const io::StrictNode& node, sim::ReflexConfig& c);
  void read_places(const io::StrictNode& node, std::map<std::string, Pose2>& places);
  void read_missions(const io::StrictNode& node, Scenario& s);
  // Adds the errands of one entry, each with the node its time comes from.
  void read_errand(const io::StrictNode& node, const Scenario& s,
                   std::vector<std::pair<mission::Errand, io::StrictNode>>& out);
  void read_pictures(const io::StrictNode& node, PictureConfig& c);
  void read_outputs(const io::StrictNode& node, OutputConfig& c);
  void read_planner(const io::StrictNode& node, planning::PlannerConfig& c);
  void read_follower(const io::StrictNode& node, planning::FollowerConfig& c);
  void read_learning(const io::StrictNode& node, conditioning::LearningConfig& c);
  // `model_named`: the learning section names a model, which conditioning.enabled must then agree with.
  void read_conditioning(const io::StrictNode& node, mission::RunConfig& run, bool model_named);
  void read_per_event(const io::StrictNode& node, std::array<double, conditioning::kEventTypeCount>& values,
                      bool degrees);
  conditioning::Grid read_grid(const io::StrictNode& node, const Scenario& s) const;

  // Values: each reads an optional key into its field and notes where it came from.
  void number(const io::StrictNode& parent, const std::string& key, double& field);
  void degrees(const io::StrictNode& parent, const std::string& key, double& field);
  void whole(const io::StrictNode& parent, const std::string& key, int& field);
  void whole(const io::StrictNode& node, int& field);
  void flag(const io::StrictNode& parent, const std::string& key, bool& field);
  void point(const io::StrictNode& node, Eigen::Vector2d& p);
  void points(const io::StrictNode& node, std::size_t min, std::size_t max,
              std::vector<Eigen::Vector2d>& out);
  void pose(const io::StrictNode& node, Pose2& p);

  std::filesystem::path file_;
  std::filesystem::path folder_;
  Origins origins_;
};

}  // namespace groundhog::scenario::detail
