#include "uavbench/eval/suite/demonstration_teacher.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/eval/suite/demonstration_source.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench::eval {

namespace {

constexpr const char* kWarmStartSetting = "warm_start";

// `--demonstrations planner:` says what is wrong in its own flag's words;
// here the flag is --teacher.
InputError teacher_error(const std::string& spec, const InputError& error) {
  std::string why = error.what();
  const std::string flag = "--demonstrations ";
  if (why.rfind(flag, 0) == 0) {
    const std::size_t colon = why.find(": ");
    why = colon == std::string::npos ? why.substr(flag.size()) : why.substr(colon + 2);
  }
  return InputError("--teacher " + spec + ": " + why);
}

rl::DemonstrationSource parse_part(const std::string& spec, const std::string& part) {
  if (part.empty()) throw InputError("--teacher " + spec + ": an empty planner (give NAME[:SECONDS][:KEY=VALUE]..., or A+B)");
  try {
    rl::DemonstrationSource source = rl::parse_demonstration_source("planner:" + part);
    make_demonstration_planner(source);  // an unknown planner, setting or value fails here
    return source;
  } catch (const InputError& error) {
    throw teacher_error(spec, error);
  }
}

// One planner's run on a query and the replay of its answer.
struct StageRun {
  TeacherStage record;
  std::optional<Flight> flight;  // empty: no path
  std::string message;           // the planner's own words
};

StageRun run_stage(const rl::DemonstrationSource& source, const Scene& scene, std::uint64_t seed,
                   const std::string& warm_start_file) {
  StageRun run;
  run.record.planner = source.planner;
  try {
    std::unique_ptr<Planner> planner = make_demonstration_planner(source);
    if (!warm_start_file.empty()) planner->settings().set(kWarmStartSetting, warm_start_file, source.planner);
    const PlanResult result = planner->plan(scene, PlanBudget{source.seconds}, seed);
    run.record.status = to_string(result.status);
    run.record.planning_time_s = result.planning_time_s;
    run.message = result.message;
    if (!result.path.empty()) {
      // Scored by replay, never by the planner's own numbers.
      run.flight = replay(scene, result.path);
      run.record.total_return = run.flight->total_return;
      run.record.clean = run.flight->success && !run.flight->collided;
    }
  } catch (const std::exception& error) {
    run.record.status = "error";
    run.message = error.what();
  }
  return run;
}

// Why a stage gave no clean answer, in a few words.
std::string why_not_clean(const StageRun& run) {
  std::string why = run.record.planner + ": ";
  if (!run.flight) {
    why += "no path (" + run.record.status + ")";
  } else if (!run.flight->success) {
    why += run.flight->collided ? "does not land and collides" : "does not land";
  } else {
    why += "lands but collides (" + std::to_string(run.flight->collision_steps) + " states)";
  }
  return run.message.empty() ? why : why + ": " + run.message;
}

// Clean beats not clean; then landed beats not landed; then the return;
// the earlier stage on a tie.
bool better(const StageRun& a, const StageRun& b) {
  if (!b.flight) return false;
  if (!a.flight) return true;
  if (a.record.clean != b.record.clean) return b.record.clean;
  if (a.flight->success != b.flight->success) return b.flight->success;
  return b.flight->total_return > a.flight->total_return;
}

}  // namespace

std::uint64_t teacher_stage_seed(std::uint64_t query_seed, int stage) {
  // Another SplitMix64 step: a stream apart from the query's draw.
  std::uint64_t x = query_seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(stage);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

DemonstrationTeacher::DemonstrationTeacher(const std::string& spec) : spec_(spec) {
  const std::size_t plus = spec.find('+');
  first_ = parse_part(spec, spec.substr(0, plus));
  first_takes_warm_start_ = make_demonstration_planner(first_)->settings().has(kWarmStartSetting) &&
                            std::none_of(first_.planner_settings.begin(), first_.planner_settings.end(),
                                         [](const auto& setting) { return setting.first == kWarmStartSetting; });
  if (plus == std::string::npos) return;
  const std::string rest = spec.substr(plus + 1);
  if (rest.find('+') != std::string::npos) throw InputError("--teacher " + spec + ": a chain has two planners (A+B), not more");
  second_ = parse_part(spec, rest);
  const std::unique_ptr<Planner> second = make_demonstration_planner(second_);
  if (!second->settings().has(kWarmStartSetting)) {
    throw InputError("--teacher " + spec + ": " + second_.planner +
                     " takes no warm start, so it cannot continue a chain (the NLopt planners do: nlopt-slsqp)");
  }
  for (const auto& [key, value] : second_.planner_settings) {
    if (key == kWarmStartSetting) {
      throw InputError("--teacher " + spec + ": the chain sets " + second_.planner + "'s warm_start itself (to " + first_.planner +
                       "'s path)");
    }
  }
}

TeacherAnswer DemonstrationTeacher::answer(const Scene& scene, const Query& query, std::uint64_t query_seed,
                                           const std::filesystem::path& scratch, const Path* warm_start) const {
  const Scene fixed = scene_for_query(scene, query);
  std::vector<StageRun> runs;
  std::string first_warm_start;
  if (warm_start && !warm_start->empty() && takes_warm_start()) {
    first_warm_start = (scratch / ("warm-start-given-" + std::to_string(query.id) + ".csv")).string();
    write_path_csv(*warm_start, first_warm_start);
  }
  runs.push_back(run_stage(first_, fixed, teacher_stage_seed(query_seed, 1), first_warm_start));
  if (!first_warm_start.empty()) std::filesystem::remove(first_warm_start);
  if (chained()) {
    std::string warm_start;
    if (runs.front().flight) {
      warm_start = (scratch / ("warm-start-" + std::to_string(query.id) + ".csv")).string();
      write_path_csv(runs.front().flight->path, warm_start);
    }
    runs.push_back(run_stage(second_, fixed, teacher_stage_seed(query_seed, 2), warm_start));
    if (!warm_start.empty()) std::filesystem::remove(warm_start);
  }

  TeacherAnswer answer;
  LibraryEntry& entry = answer.entry;
  entry.index = query.id;
  entry.query_seed = query_seed;
  entry.query = query;
  entry.first = runs.front().record;
  if (chained()) entry.second = runs.back().record;
  const StageRun* best = &runs.front();
  for (const StageRun& run : runs) {
    entry.planning_time_s += std::isnan(run.record.planning_time_s) ? 0.0 : run.record.planning_time_s;
    if (better(*best, run)) best = &run;
  }
  entry.status = best->record.status;
  if (best->flight) {
    const Flight& flight = *best->flight;
    entry.total_return = flight.total_return;
    entry.landed = flight.success;
    entry.collided = flight.collided;
    entry.steps = flight.steps;
    entry.min_clearance = flight.min_clearance;
  }
  entry.clean = best->record.clean;
  if (entry.clean) {
    entry.kept = best->record.planner;
    answer.path = best->flight->path;
  } else {
    for (const StageRun& run : runs) entry.message += (entry.message.empty() ? "" : "; ") + why_not_clean(run);
  }
  return answer;
}

}  // namespace uavbench::eval
