// `uavbench rollout`: fly a torque sequence through a scene and score it.
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"

namespace uavbench::cli {

namespace {

struct RolloutOptions {
  std::string scene;                  // built-in name or YAML file
  std::string actions;                // one torque per line; empty: zero torque
  std::string out;                    // trajectory CSV; empty: none written
  std::optional<std::uint64_t> seed;  // draws start and goal of a randomised scene
};

// A CSV with a `tau` column: a path (its torques, one per transition) or
// any table of torques (every row).
std::vector<double> read_torque_column(const std::string& text, const std::string& file) {
  const CsvTable table = CsvTable::parse(text, file);
  if (!table.has_column("tau")) throw InputError(file + ":1: a CSV header without a 'tau' column");
  bool is_path = true;
  for (const char* column : {"t", "x", "y", "z", "psi", "psi_dot"}) is_path = is_path && table.has_column(column);
  if (is_path) return read_path_csv(table).torques();
  return table.numbers("tau");
}

// True when the first line that is not blank or a comment is a CSV header.
bool looks_like_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string content = line.substr(0, line.find('#'));
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    double ignored = 0.0;
    return !parse_finite_double(content, &ignored) && content.find("tau") != std::string::npos;
  }
  return false;
}

// One torque per line (blank lines and '#' comments are skipped), or a CSV
// with a `tau` column such as a planner's path.csv.
std::vector<double> read_torques(const std::string& file) {
  const std::string text = read_file(file);
  if (looks_like_csv(text)) return read_torque_column(text, file);
  std::istringstream in(text);
  std::vector<double> torques;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const std::string content = line.substr(0, line.find('#'));
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    double tau = 0.0;
    if (!parse_finite_double(content, &tau)) {
      throw InputError(file + ":" + std::to_string(line_number) +
                       ": expected one finite torque per line (or a CSV with a 'tau' column), got '" + content + "'");
    }
    torques.push_back(tau);
  }
  return torques;
}

std::string trajectory_csv(const Flight& flight) {
  std::string text = "t,x,y,z,psi,psi_dot,tau,reward,in_landing,collision\n";
  for (std::size_t i = 0; i < flight.path.size(); ++i) {
    const PathSample& p = flight.path.samples[i];
    for (double v : {p.t, p.state.x, p.state.y, p.state.z, p.state.psi, p.state.psi_dot, p.tau, flight.rewards[i]}) {
      text += format_double(v);
      text += ',';
    }
    text += flight.in_landing[i] ? "1," : "0,";
    text += flight.collision[i] ? "1\n" : "0\n";
  }
  return text;
}

int run_rollout(const RolloutOptions& options) {
  const Scene scene = load_scene(options.scene);
  const std::vector<double> torques = options.actions.empty() ? std::vector<double>{} : read_torques(options.actions);
  UavEnvironment env(scene);
  if (options.seed) env.reset(*options.seed);
  const Flight flight = fly(scene, env.state(), env.goal(), torques);
  if (!options.out.empty()) {
    create_output_file_directory(options.out, "--out");
    write_file_atomically(options.out, trajectory_csv(flight));
  }

  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["return"] = flight.total_return;
  summary["steps"] = flight.steps;
  // Apart, as in the report: a landing through obstacles is not a success.
  summary["landed"] = flight.success;
  summary["clean"] = flight.success && !flight.collided;
  summary["collided"] = flight.collided;
  summary["collision_steps"] = flight.collision_steps;
  // JSON has no infinity: a scene without obstacles has no finite clearance.
  summary["min_clearance"] = std::isfinite(flight.min_clearance) ? nlohmann::json(flight.min_clearance) : nullptr;
  summary["final_state"] = flight.path.samples.back().state.to_array();
  if (torques.size() > static_cast<std::size_t>(flight.steps)) summary["torques_unused"] = torques.size() - flight.steps;
  std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace

void add_rollout_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<RolloutOptions>();
  CLI::App* command = app.add_subcommand(
      "rollout", "Fly a torque sequence from the scene's start until it lands or reaches the ground; print a JSON summary");
  command->add_option("--scene", options->scene, "Built-in scene name or scene YAML file")->required();
  command->add_option("--actions", options->actions,
                      "File with one torque per line, or a CSV with a tau column such as a path.csv (clipped to the scene's bounds; missing torques are 0). "
                      "Default: zero torque throughout");
  command->add_option("--out", options->out,
                      "Write the trajectory as CSV: t,x,y,z,psi,psi_dot,tau,reward,in_landing,collision");
  command->add_option("--seed", options->seed, "Draw start and goal of a randomised scene from this seed")->check(kSeedValidator);
  command->callback([&action, options] { action = [options] { return run_rollout(*options); }; });
}

}  // namespace uavbench::cli
