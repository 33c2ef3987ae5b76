// `uavbench eval --policy DIR --queries FILE [--fallback TEACHER]`: one
// deterministic flight per query, timed, then scored like every other
// method's answers (query_scoring.hpp); with a fallback, a planner answers
// where the flight does not land clean (docs/generalisation.md, "Fallback
// to a planner").
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "eval_options.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/suite/demonstration_teacher.hpp"
#include "uavbench/eval/suite/query_difficulty.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/policy_rollout.hpp"

namespace uavbench::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point started) { return std::chrono::duration<double>(Clock::now() - started).count(); }

// A scratch folder for the teacher's warm-start files, gone with the run
// (and never inside --out, which is written all at once or not at all).
class ScratchDirectory {
 public:
  ScratchDirectory() {
    path_ = std::filesystem::temp_directory_path() /
            ("uavbench-fallback-" + std::to_string(::getpid()) + "-" +
             std::to_string(Clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The policy's flight, replayed in the query's scene; where it does not
// land clean and a teacher is given, the teacher's clean answer instead
// (warm-started from the flight where its first planner takes one). Without
// a clean one from the teacher the flight stays the answer: the fallback
// never makes an answer worse.
class PolicyWithFallback {
 public:
  PolicyWithFallback(const Scene& scene, rl::LoadedPolicy& policy, const eval::DemonstrationTeacher* teacher,
                     std::uint64_t seed)
      : scene_(scene), environment_(scene), policy_(policy), teacher_(teacher), seed_(seed) {
    if (teacher_) scratch_.emplace();
  }

  rl::PolicyRollout fly(const Query& query) {
    return rl::rollout_policy(*policy_.agent, policy_.info.normalizer, policy_.info.action_scaling, environment_,
                              query.start, query.goal);
  }

  eval::QueryAnswer answer(const Query& query) {
    const auto started = Clock::now();
    const rl::PolicyRollout flight = fly(query);
    if (!teacher_) return eval::QueryAnswer(flight.path, seconds_since(started), "flown");
    // Replayed, not taken from the rollout's own flags: the scorer replays too.
    const Flight replayed = replay(scene_for_query(scene_, query), flight.path);
    eval::QueryAnswer answer(flight.path, 0.0, "flown");
    answer.source = eval::kPolicySource;
    answer.policy_s = seconds_since(started);
    if (!(replayed.success && !replayed.collided)) {
      const eval::TeacherAnswer taught =
          teacher_->answer(scene_, query, seed_ + static_cast<std::uint64_t>(query.id), scratch_->path(), &flight.path);
      answer.fallback_s = taught.entry.planning_time_s;
      if (!taught.path.empty()) {
        answer.path = taught.path;
        answer.status = taught.entry.status;
        answer.source = taught.entry.kept;
      }
    }
    answer.answer_s = seconds_since(started);
    return answer;
  }

 private:
  const Scene& scene_;
  UavEnvironment environment_;
  rl::LoadedPolicy& policy_;
  const eval::DemonstrationTeacher* teacher_;
  std::uint64_t seed_;
  std::optional<ScratchDirectory> scratch_;  // with a teacher only
};

// The teacher speaks of --teacher (`demos`' flag); here the flag is --fallback.
eval::DemonstrationTeacher fallback_teacher(const std::string& spec) {
  try {
    return eval::DemonstrationTeacher(spec);
  } catch (const InputError& error) {
    const std::string why = error.what();
    const std::string flag = "--teacher ";
    throw InputError(why.rfind(flag, 0) == 0 ? "--fallback " + why.substr(flag.size()) : why);
  }
}

}  // namespace

int run_eval_queries(const EvalOptions& options) {
  const Scene scene = load_scene(scene_to_fly(options));
  const std::vector<Query> queries = read_queries_csv(options.queries);
  check_queries_for_scene(queries, scene, options.queries);
  const eval::VehicleConfig vehicle = vehicle_config(options);
  // The teacher is checked (its planners made once) before any output.
  std::optional<eval::DemonstrationTeacher> teacher;
  if (!options.fallback.empty()) teacher.emplace(fallback_teacher(options.fallback));
  const std::string file = policy_file(options);
  rl::LoadedPolicy policy = rl::load_policy_file(file);
  rl::check_uav_policy(policy, file);
  // A policy that never saw another start or goal still answers; how well
  // is what the numbers say, but the user should know what was asked. Read
  // before any output, and only for the note: a training scene given as a
  // relative file may not load from here, and --scene does not need it.
  std::optional<Scene> trained_on;
  try {
    trained_on = options.scene.empty() ? scene : load_scene(training_scene(options));
  } catch (const InputError&) {
  }
  create_output_directory(options.out, "--out");
  std::cerr << "uavbench eval: policy " << file << ", " << queries.size() << " queries of scene " << scene.name << " ("
            << options.queries << ")" << (teacher ? ", fallback " + teacher->spec() : "") << ", out " << options.out << '\n';
  if (trained_on && !is_randomised(*trained_on)) {
    std::cerr << "uavbench eval: note: the policy was trained on " << trained_on->name
              << ", which has one start and one goal; these queries ask for others\n";
  }

  const eval::QueryScorer scorer(scene, vehicle);
  PolicyWithFallback answerer(scene, policy, teacher ? &*teacher : nullptr, options.seed);
  // One untimed flight first: the first timed answer would otherwise pay for
  // cold caches and first-touch memory, and show up as the p95 of a few
  // hundred sub-millisecond answers. Deterministic: it changes no answer.
  if (!queries.empty()) answerer.fly(queries.front());
  const eval::QueryRun run = eval::answer_queries(
      scorer, queries, [&](const Query& query) { return answerer.answer(query); }, "uavbench eval", 50);
  const std::vector<bool> easy = eval::easy_queries(scene, queries);
  QueriesSummary summary = eval::summarise_queries(run.outcomes, &easy);
  if (summary.fallback) summary.fallback->teacher = options.fallback;
  summary.scene = scene.name;
  summary.query_file = options.queries;
  summary.method = "policy";
  summary.source = file;
  summary.vehicle = options.vehicle.empty() ? "default" : options.vehicle;
  eval::write_query_results(options.out, summary, run.outcomes, run.paths);
  std::cout << nlohmann::json(summary).dump() << '\n';
  return 0;
}

}  // namespace uavbench::cli
