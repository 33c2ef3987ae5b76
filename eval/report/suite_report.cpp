#include "uavbench/eval/report/suite_report.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <optional>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cell_grouping.hpp"
#include "uavbench/eval/report/paper_reference.hpp"
#include "uavbench/eval/report/report_cells.hpp"
#include "uavbench/eval/report/report_figures.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"
#include "uavbench/eval/report/generalisation_figures.hpp"
#include "uavbench/eval/report/generalisation_table.hpp"
#include "uavbench/eval/report/locomotion_figures.hpp"
#include "uavbench/eval/report/locomotion_table.hpp"
#include "uavbench/eval/report/planner_table.hpp"
#include "uavbench/eval/report/teacher_table.hpp"
#include "uavbench/eval/report/tracking_table.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

namespace fs = std::filesystem;
using report::fixed;
using report::plus_minus;
using report::summarise;
using report::csv_number;
using report::fraction;
using report::markdown_table;
using report::joined;
using report::listed;

namespace {

using report::Cells;
using report::Grouping;
using report::group;
using report::collect;
using report::count;

// Empty for a single seed: a spread of zero would claim a precision that one
// run cannot have.
std::string csv_std(const report::Summary& s) { return s.n > 1 ? csv_number(s.std) : ""; }

// "k/n", or "–" when there is nothing to count among.
std::string fraction_of(int k, int n) { return n > 0 ? fraction(k, n) : "–"; }

// Per scene, every method side by side: the comparison this tool is for.
std::string comparison_section(const Grouping& g, std::string* csv) {
  std::ostringstream md;
  *csv = "scene,method,kind,cells,paths,successes,clean_successes,collisions,return_mean,return_std,"
         "min_clearance_mean,compute_time_s_mean,compute_time_s_std,track_rms_pos_mean,track_rms_yaw_mean,"
         "tracked_collisions\n";
  md << "## Planners and learners side by side\n\n"
        "Landing, collisions and return are the replay of each method's final path in the scene (the same scoring for all); "
        "\"paths\" counts the seeds on which the method produced a path at all, and \"collided\" and \"tracked "
        "collisions\" count among those. A path lands when it ends in the landing square, even after hitting an "
        "obstacle; \"landed clean\" counts the landings without a collision. Compute time is training wall time for "
        "learners and planning time for planners; tracking is the tilted hexarotor under backstepping control flying "
        "that path. Mean ± std over seeds, \"(n of N)\" where only n seeds had a value.\n\n";
  for (const std::string& scene : g.scenes) {
    std::vector<std::vector<std::string>> rows;
    for (const std::string& method : g.methods) {
      auto it = g.cells.find({scene, method});
      if (it == g.cells.end()) continue;
      const Cells& c = it->second;
      const auto ret = summarise(collect(c, [](const CellResult& r) { return r.total_return; }));
      const auto clearance = summarise(collect(c, [](const CellResult& r) { return r.min_clearance; }));
      const auto compute = summarise(collect(c, [](const CellResult& r) { return r.compute_time_s(); }));
      const auto rms_pos = summarise(collect(c, [](const CellResult& r) { return r.track_rms_pos * 100; }));
      const auto rms_yaw = summarise(collect(c, [](const CellResult& r) { return r.track_rms_yaw; }));
      const int paths = count(c, [](const CellResult& r) { return r.evaluated; });
      const int successes = count(c, [](const CellResult& r) { return r.success; });
      const int clean = count(c, [](const CellResult& r) { return r.success && !r.collided; });
      const int collisions = count(c, [](const CellResult& r) { return r.evaluated && r.collided; });
      const int tracked_collisions = count(c, [](const CellResult& r) { return r.evaluated && r.track_collided; });
      const std::size_t n = c.size();
      rows.push_back({method, c.front()->kind, fraction(paths, n), fraction(successes, n), fraction(clean, n),
                      fraction_of(collisions, paths), report::plus_minus_of(ret, n, 3),
                      report::plus_minus_of(clearance, n, 3), report::plus_minus_of(compute, n, 1),
                      report::plus_minus_of(rms_pos, n, 2), report::plus_minus_of(rms_yaw, n, 4),
                      fraction_of(tracked_collisions, paths)});
      *csv += scene + "," + method + "," + c.front()->kind + "," + std::to_string(n) + "," + std::to_string(paths) + "," +
              std::to_string(successes) + "," + std::to_string(clean) + "," + std::to_string(collisions) + "," +
              csv_number(ret.mean) + "," + csv_std(ret) + "," + csv_number(clearance.mean) + "," +
              csv_number(compute.mean) + "," + csv_std(compute) + "," + csv_number(rms_pos.mean / 100) + "," +
              csv_number(rms_yaw.mean) + "," + std::to_string(tracked_collisions) + "\n";
    }
    md << "### " << scene << "\n\n"
       << markdown_table({"method", "kind", "paths", "landed", "landed clean", "collided", "return",
                          "min clearance [m]", "compute [s]", "track RMS pos [cm]", "track RMS yaw [rad]",
                          "tracked collisions"},
                         rows)
       << "\n";
  }
  return md.str();
}

// The paper's learning results: Table III (learning time) and the counts
// of successful training episodes, plus the stability of the final policy,
// each beside the paper's figure where the paper has one.
std::string learning_section(const Grouping& g, std::string* csv) {
  std::ostringstream md;
  *csv = "scene,method,seeds,episodes,training_successes_mean,training_successes_std,learning_time_min_mean,"
         "learning_time_min_std,final_return_mean,final_return_std,final_successes,last10_landed_mean,"
         "first_landing_episode_mean,paper_training_successes,paper_learning_time_min,paper_final_return,"
         "steps_per_s_mean,training_clean_successes_mean,last10_landed_clean_mean\n";
  bool any = false;
  std::ostringstream tables;
  for (const std::string& scene : g.scenes) {
    std::vector<std::vector<std::string>> rows;
    for (const std::string& method : g.methods) {
      auto it = g.cells.find({scene, method});
      if (it == g.cells.end() || it->second.front()->kind != "learner") continue;
      const Cells& c = it->second;
      any = true;
      const auto successes = summarise(collect(c, [](const CellResult& r) { return r.training_successes; }));
      const auto clean = summarise(collect(c, [](const CellResult& r) { return r.training_clean_successes; }));
      const auto minutes = summarise(collect(c, [](const CellResult& r) { return r.training_wall_s / 60.0; }));
      const auto steps_per_s = summarise(collect(c, [](const CellResult& r) { return r.training_steps / r.training_wall_s; }));
      const auto ret = summarise(collect(c, [](const CellResult& r) { return r.total_return; }));
      const auto last10 = summarise(collect(c, [](const CellResult& r) {
        return r.evaluations ? double(r.last10_evaluations_landed) : CellResult::kMissing;
      }));
      const auto last10_clean = summarise(collect(c, [](const CellResult& r) { return r.last10_evaluations_clean; }));
      const auto first = summarise(collect(c, [](const CellResult& r) {
        return r.first_landing_episode >= 0 ? double(r.first_landing_episode) : CellResult::kMissing;
      }));
      const int final_successes = count(c, [](const CellResult& r) { return r.success; });
      // Seeds of one cell share their budget; should they not (a suite file
      // edited between sessions), the range shows it and the paper's counts
      // are left out.
      auto range = [&](int CellResult::*field) {
        const auto [low, high] = std::minmax_element(c.begin(), c.end(), [&](const CellResult* a, const CellResult* b) { return a->*field < b->*field; });
        return std::pair<int, int>{(*low)->*field, (*high)->*field};
      };
      const auto [episodes, most_episodes] = range(&CellResult::training_episodes);
      const auto [scene_starts, most_scene_starts] = range(&CellResult::scene_start_episodes);
      auto spell = [](int low, int high) { return low == high ? std::to_string(low) : std::to_string(low) + "–" + std::to_string(high); };
      // The paper's counts are out of 2000 episodes from its start: beside
      // fewer they would mislead.
      const auto paper = scene_starts == 2000 && most_scene_starts == 2000
                             ? report::paper_learning_result(c.front()->name, scene)
                             : std::nullopt;
      const std::string episodes_text =
          spell(episodes, most_episodes) +
          (scene_starts != episodes || most_scene_starts != most_episodes
               ? " (" + spell(scene_starts, most_scene_starts) + " from the scene's start)"
               : "");
      const std::size_t n = c.size();
      const bool paper_return = paper && paper->final_return;
      rows.push_back({method, episodes_text, report::plus_minus_of(successes, n, 1),
                      paper ? std::to_string(paper->training_successes) : "–", report::plus_minus_of(clean, n, 1),
                      report::plus_minus_of(minutes, n, 2),
                      paper ? fixed(paper->learning_time_h * 60, 0) : "–", report::plus_minus_of(steps_per_s, n, 0),
                      report::plus_minus_of(ret, n, 3),
                      paper_return ? "≈ " + fixed(*paper->final_return, 0) : "–", fraction(final_successes, n),
                      report::plus_minus_of(last10, n, 1), report::plus_minus_of(last10_clean, n, 1),
                      first.n ? plus_minus(first, 0) + " (" + report::count_of(first.n, "seed") + ")" : "never"});
      *csv += scene + "," + method + "," + std::to_string(c.size()) + "," + std::to_string(episodes) + "," +
              csv_number(successes.mean) + "," + csv_std(successes) + "," + csv_number(minutes.mean) + "," +
              csv_std(minutes) + "," + csv_number(ret.mean) + "," + csv_std(ret) + "," +
              std::to_string(final_successes) + "," + csv_number(last10.mean) + "," + csv_number(first.mean) + "," +
              (paper ? std::to_string(paper->training_successes) : "") + "," +
              (paper ? csv_number(paper->learning_time_h * 60) : "") + "," +
              (paper_return ? csv_number(*paper->final_return) : "") + "," + csv_number(steps_per_s.mean) + "," +
              csv_number(clean.mean) + "," + csv_number(last10_clean.mean) + "\n";
    }
    if (rows.empty()) continue;
    tables << "### " << scene << "\n\n"
           << markdown_table({"learner", "episodes", "successful training episodes", "paper", "of them without collision", "learning time [min]",
                              "paper [min]", "env steps/s", "final return", "paper", "final success", "last 10 evals landed",
                              "of them clean", "first landing (episode)"},
                             rows)
           << "\n";
  }
  if (!any) return "";
  md << "## Learning\n\n"
        "The paper's Table III (learning time) and its counts of successful training episodes (those that end in "
        "the landing square, as the paper counts them, whether or not they hit an obstacle on the way; the next "
        "column counts those that did not); the final return "
        "and success are the deterministic policy's path replayed; \"last 10 evals landed\" counts how many of the "
        "last ten periodic deterministic evaluations landed (stability), whether or not they hit an obstacle, like "
        "\"first landing\"; \"of them clean\" counts those without a collision (– for runs whose evals.csv "
        "predates its collided column). Mean ± std over seeds. The \"paper\" "
        "columns are the SACHER paper's single runs (Section IV, Table III) where it has the agent and scene; its "
        "learning times are on its own hardware. \"env steps/s\" is the training throughput: environment steps, each "
        "followed by one gradient update after the warm-up, per second of wall time. Every training episode is in "
        "`tables/curves.csv`.\n\n"
     << tables.str();
  return md.str();
}

// Every learner's training curve in one long table, for plotting elsewhere.
std::string curves_csv(const fs::path& root, const Grouping& g) {
  std::string csv = "scene,method,seed,episode,steps,return,success,collided,wall_s\n";
  for (const std::string& scene : g.scenes) {
    for (const std::string& method : g.methods) {
      auto it = g.cells.find({scene, method});
      if (it == g.cells.end() || it->second.front()->kind != "learner") continue;
      for (const CellResult* c : it->second) {
        const fs::path file = kTrainCurveFile.in_cell(root / c->dir);
        if (!fs::exists(file)) continue;
        const CsvTable curve = CsvTable::read(file.string());
        const std::string prefix = scene + "," + method + "," + std::to_string(c->seed) + ",";
        for (std::size_t i = 0; i < curve.rows(); ++i) {
          using C = CurveColumns;
          csv += prefix + csv_number(curve.number(i, C::kEpisode)) + "," + csv_number(curve.number(i, C::kSteps)) + "," +
                 csv_number(curve.number(i, C::kReturn)) + "," + csv_number(curve.number(i, C::kSuccess)) + "," +
                 csv_number(curve.number(i, C::kCollided)) + "," + csv_number(curve.number(i, C::kWallS)) + "\n";
        }
      }
    }
  }
  return csv;
}

// suite.json, the record of the suite's runs; nullopt when there is none.
std::optional<nlohmann::json> read_suite_record(const fs::path& root) {
  const fs::path file = root / "suite.json";
  if (!fs::exists(file)) return std::nullopt;
  try {
    return nlohmann::json::parse(read_file(file.string()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a suite record: " + e.what());
  }
}

// Which build of which commit ran each session of the suite.
std::string provenance_section(const nlohmann::json& provenance, const fs::path& file) {
  std::ostringstream md;
  try {
    md << "Runs of this suite:\n\n";
    for (const auto& session : provenance.value("sessions", nlohmann::json::array())) {
      const auto source = session.value("source", nlohmann::json::object());
      const int jobs = session.value("jobs", 1);
      md << "- " << session.value("started_at", "?") << ": commit `" << source.value("commit", "unknown") << "`"
         << (source.value("dirty", false) ? " with uncommitted changes" : "") << ", " << report::count_of(static_cast<std::size_t>(jobs), "job")
         << (session.value("resume", false) ? ", resumed" : "") << "\n";
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a suite record: " + e.what());
  }
  return md.str() + "\n";
}

// The suite's own name, else the directory's.
std::string suite_title(const fs::path& root, const std::optional<nlohmann::json>& record) {
  if (record && record->contains("suite") && (*record)["suite"].is_string()) return (*record)["suite"].get<std::string>();
  return fs::absolute(root).lexically_normal().filename().string();
}

}  // namespace

std::string write_suite_report(const std::string& dir) { return write_suite_report(ReportRequest{dir, "", {}, {}, {}}); }

std::string write_suite_report(const ReportRequest& request) {
  const fs::path root = request.dir;
  const fs::path out = request.out.empty() ? root : fs::path(request.out);
  const std::vector<CellResult> own_all = read_suite_results(request.dir);
  const std::vector<CellResult> own = report::select_cells(own_all, request);
  const std::vector<CellResult> reused = report::reused_cells(request, own_all, own);
  std::vector<CellResult> all = own;
  all.insert(all.end(), reused.begin(), reused.end());
  // Tables and figures in the order of the report's scenes, the suite's own
  // methods before the reused ones (own cells are in that order already).
  std::stable_sort(all.begin(), all.end(), [](const CellResult& a, const CellResult& b) {
    return std::tie(a.scene_index, a.method_index, a.seed) < std::tie(b.scene_index, b.method_index, b.seed);
  });
  std::error_code ec;
  fs::create_directories(out / "tables", ec);
  fs::create_directories(out / "figures", ec);
  if (ec) throw InputError(out.string() + ": cannot create tables/ and figures/: " + ec.message());

  const std::optional<nlohmann::json> record = read_suite_record(root);
  std::ostringstream md;
  md << "# Suite report: " << suite_title(root, record) << "\n\n";
  md << "Made by `uavbench report " << request.dir;
  if (!request.out.empty()) md << " --out " << request.out;
  if (!request.scenes.empty()) md << " --scenes " << joined(request.scenes, ",");
  if (!request.methods.empty()) md << " --methods " << joined(request.methods, ",");
  for (const ReusedCells& source : request.with) md << " --with " << source.dir << ":" << joined(source.methods, ",");
  md << "` from " << report::count_of(own.size(), "finished cell");
  if (fs::exists(root / "suite.yaml")) md << " of the suite in `" << (root / "suite.yaml").string() << "`";
  md << ". Tables are also in `tables/` as CSV.\n\n";
  md << report::reused_section(request, reused);
  if (record) md << provenance_section(*record, root / "suite.json");
  std::vector<FailedCell> failed = read_failed_cells(request.dir);
  std::erase_if(failed, [&](const FailedCell& f) {
    return !listed(request.scenes, f.scene) || !listed(request.methods, f.method);
  });
  if (!failed.empty()) {
    md << "## Failed cells\n\n" << failed.size() << (failed.size() == 1 ? " cell failed and is" : " cells failed and are")
       << " in no table below; once the cause is mended, `uavbench suite FILE.yaml --out " << request.dir
       << " --resume` runs " << (failed.size() == 1 ? "it" : "them") << " again.\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const FailedCell& f : failed) rows.push_back({f.dir, f.reason});
    md << markdown_table({"cell", "why"}, rows) << "\n";
  }
  if (own.empty()) md << "No cell has finished yet.\n\n";

  std::string comparison_csv, learning_csv, tracking_csv, curves;
  std::string planners_csv, teachers_csv;
  report::GeneralisationCsv generalisation_csv;
  std::string locomotion_csv, locomotion_time_csv;
  // The sections in order, each with the cells it takes (report_cells.hpp).
  using report::ReportSection;
  using Takes = ReportSection::Takes;
  using In = std::vector<CellResult>;
  md << report::write_sections(
      {
          {Takes::kPathCells, [&](const In& cells) { return comparison_section(group(cells), &comparison_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return learning_section(group(cells), &learning_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return report::figures_section(root, out, cells); }},
          {Takes::kPathCells, [&](const In& cells) { return report::planner_section(cells, &planners_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return report::teacher_section(cells, &teachers_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return report::tracking_section(cells, &tracking_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return report::generalisation_section(cells, &generalisation_csv); }},
          {Takes::kPathCells, [&](const In& cells) { return report::generalisation_figures_section(root, out, cells); }},
          {Takes::kPathCells, [&](const In& cells) { return (curves = curves_csv(root, group(cells)), std::string()); }},
          {Takes::kLocomotionCells,
           [&](const In& cells) {
             return report::locomotion_section(cells, report::this_machine(), &locomotion_csv, &locomotion_time_csv);
           }},
          {Takes::kLocomotionCells, [&](const In& cells) { return report::locomotion_figures_section(out, cells); }},
      },
      all);

  // The report and its tables, together: never a report of other tables,
  // nor one beside a table left from a report that had rows this one lacks.
  FileBatch outputs;
  auto table = [&](const std::string& name, const std::string& csv) {
    const std::string file = (out / "tables" / name).string();
    if (csv.empty()) {
      outputs.remove(file);
    } else {
      outputs.add(file, csv);
    }
  };
  table("comparison.csv", comparison_csv);
  table("learning.csv", learning_csv);
  table("curves.csv", curves);
  table("cells.csv", tracking_csv);
  table("planners.csv", planners_csv);
  table("teachers.csv", teachers_csv);
  table("generalisation.csv", generalisation_csv.methods);
  table("generalisation_seeds.csv", generalisation_csv.seeds);
  table("generalisation_vs_planners.csv", generalisation_csv.versus_planners);
  table("time_profiles.csv", generalisation_csv.time_profiles);
  table("time_profile_break_even.csv", generalisation_csv.time_profile_break_even);
  // A scene's further query files K: the same tables, -K after the name.
  for (std::size_t k = 2; k <= generalisation_csv.further.size() + 1; ++k) {
    const report::GeneralisationCsv& further = generalisation_csv.further[k - 2];
    const std::string suffix = "-" + std::to_string(k) + ".csv";
    table("generalisation" + suffix, further.methods);
    table("generalisation_seeds" + suffix, further.seeds);
    table("generalisation_vs_planners" + suffix, further.versus_planners);
    table("time_profiles" + suffix, further.time_profiles);
    table("time_profile_break_even" + suffix, further.time_profile_break_even);
  }
  table("locomotion.csv", locomotion_csv);
  table("locomotion_time.csv", locomotion_time_csv);
  const std::string report_file = (out / "report.md").string();
  outputs.add(report_file, md.str());
  outputs.commit();
  return report_file;
}

}  // namespace uavbench
