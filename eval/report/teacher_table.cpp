#include "uavbench/eval/report/teacher_table.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"

namespace uavbench::report {

namespace {

// The demonstration a learner is measured against, by its replay on the
// scene's own: the clean landing with the highest return, else the highest return.
const DemonstrationRecord& best_teacher(const std::vector<DemonstrationRecord>& demonstrations) {
  return *std::max_element(demonstrations.begin(), demonstrations.end(),
                           [](const DemonstrationRecord& a, const DemonstrationRecord& b) {
                             const auto x = a.scene_replay(), y = b.scene_replay();
                             if (x.landed_clean() != y.landed_clean()) return y.landed_clean();
                             return x.episode_return < y.episode_return;
                           });
}

std::string sources(const std::vector<DemonstrationRecord>& demonstrations) {
  std::string text;
  for (const DemonstrationRecord& d : demonstrations) text += (text.empty() ? "" : ", ") + d.source;
  return text;
}

std::string outcome(bool landed, bool collided) {
  return landed ? (collided ? "lands, collides" : "lands clean") : (collided ? "misses, collides" : "misses");
}

}  // namespace

std::string teacher_section(const std::vector<CellResult>& results, std::string* csv) {
  csv->clear();
  std::vector<const CellResult*> taught;
  for (const CellResult& r : results) {
    if (r.kind == "learner" && !r.demonstrations.empty() && r.evaluated) taught.push_back(&r);
  }
  if (taught.empty()) return "";
  *csv = "scene,method,seed,teacher,teacher_return,teacher_landed_clean,learner_return,learner_landed_clean,"
         "better_than_teacher,demonstrations\n";
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> better;  // (scene, method) -> (better, seeds)
  std::vector<std::pair<std::string, std::string>> groups;                   // in the cells' order
  std::ostringstream tables;
  std::string scene;
  std::vector<std::vector<std::string>> rows;
  auto flush = [&] {
    if (rows.empty()) return;
    tables << "### " << scene << "\n\n"
           << markdown_table({"learner", "seed", "teacher", "teacher's return", "teacher's path", "learner's final return",
                              "learner's path", "learner - teacher", "better than its teacher"},
                             rows)
           << "\n";
    rows.clear();
  };
  for (const CellResult* r : taught) {
    if (r->scene != scene) flush();
    scene = r->scene;
    const DemonstrationRecord& best = best_teacher(r->demonstrations);
    const DemonstrationRecord::SceneReplay teacher = best.scene_replay();
    const bool learner_clean = r->success && !r->collided;
    const bool beats = learner_clean && (!teacher.landed_clean() || r->total_return > teacher.episode_return);
    const auto key = std::make_pair(r->scene, r->method);
    if (!better.count(key)) groups.push_back(key);
    better[key].first += beats;
    ++better[key].second;
    rows.push_back({r->method, std::to_string(r->seed), best.source, fixed(teacher.episode_return, 3),
                    outcome(teacher.landed, teacher.collided), fixed(r->total_return, 3),
                    outcome(r->success, r->collided), fixed(r->total_return - teacher.episode_return, 3),
                    beats ? "yes" : "no"});
    *csv += r->scene + "," + r->method + "," + std::to_string(r->seed) + "," + csv_text(best.source) + "," +
            csv_number(teacher.episode_return) + "," + (teacher.landed_clean() ? "1" : "0") + "," +
            csv_number(r->total_return) + "," + (learner_clean ? "1" : "0") + "," + (beats ? "1" : "0") + "," +
            csv_text(sources(r->demonstrations)) + "\n";
  }
  flush();
  std::ostringstream md;
  md << "## Learners and their teachers\n\n"
        "Each learner that learned from demonstrations against the best of them (its teacher: the clean landing "
        "with the highest return, replayed on the scene's own, where every score is taken, not on a training scene "
        "with margins; `tables/teachers.csv` lists every demonstration of a cell). The learner ends better than its "
        "teacher when its final path lands clean with a higher return, or lands clean where the teacher's does "
        "not.\n\n";
  for (const auto& key : groups) {
    const auto [k, n] = better[key];
    md << "- `" << key.second << "` on " << key.first << ": better than its teacher on " << k << " of "
       << count_of(static_cast<std::size_t>(n), "seed") << "\n";
  }
  md << "\n" << tables.str();
  return md.str();
}

}  // namespace uavbench::report
