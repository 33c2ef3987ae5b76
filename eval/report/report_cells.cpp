#include "uavbench/eval/report/report_cells.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "uavbench/core/error.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

std::string joined(const std::vector<std::string>& names, const std::string& separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

namespace {

// The scenes and method labels a suite directory knows: those of its suite
// file (so that a report can name what has not finished yet) and of its
// finished cells (a copied suite file whose scene files were relative to
// the original may not load).
std::pair<std::set<std::string>, std::set<std::string>> known_names(const std::vector<CellResult>& results,
                                                                    const fs::path& root) {
  std::set<std::string> scenes, methods;
  for (const CellResult& r : results) {
    scenes.insert(r.scene);
    methods.insert(r.method);
  }
  try {
    const SuiteSpec spec = load_suite((root / "suite.yaml").string());
    scenes.insert(spec.scenes.begin(), spec.scenes.end());
    for (const SuiteMethod& m : spec.methods) methods.insert(m.label);
  } catch (const InputError&) {
  }
  return {scenes, methods};
}

// The method labels of `results` in the suite file's order.
std::vector<std::string> labels_in_order(const std::vector<CellResult>& results) {
  std::map<std::string, int> index;  // label -> method_index
  for (const CellResult& r : results) index.emplace(r.method, r.method_index);
  std::vector<std::string> labels;
  for (const auto& [label, i] : index) labels.push_back(label);
  std::stable_sort(labels.begin(), labels.end(), [&](const std::string& a, const std::string& b) { return index[a] < index[b]; });
  return labels;
}

// One past the highest method index the suite knows, in its cells and its
// suite file: where the rows (and colours) of other suites' methods begin,
// so that none takes a colour that one of the suite's own methods has.
int method_count(const std::vector<CellResult>& results, const fs::path& root) {
  int count = 0;
  for (const CellResult& r : results) count = std::max(count, r.method_index + 1);
  try {
    count = std::max(count, static_cast<int>(load_suite((root / "suite.yaml").string()).methods.size()));
  } catch (const InputError&) {
  }
  return count;
}

// The cells of `source`'s methods on the scenes that `own` (the report's
// own cells) has, made to sit among them: each cell's dir relative to
// `root`, so that every root / dir finds its files where they are; the
// scene's index that of the report's own cells; the methods' indices from
// *next_method_index on, in `source`'s order. A listed method that `source`
// lacks, or that has no cell on those scenes, is refused: a typo or the
// wrong directory, not an empty row.
std::vector<CellResult> cells_of(const ReusedCells& source, const std::vector<CellResult>& own, const fs::path& root,
                                 int* next_method_index) {
  const std::string option = "--with " + source.dir;
  if (source.methods.empty()) throw InputError(option + ": no method named (DIR:METHOD[,METHOD...])");
  if (!fs::is_directory(fs::path(source.dir) / "cells")) {
    throw InputError(option + ": not a suite output directory (no cells/)");
  }
  const std::vector<CellResult> theirs = read_suite_results(source.dir);
  const std::vector<std::string> their_labels = labels_in_order(theirs);
  for (const std::string& method : source.methods) {
    if (std::find(their_labels.begin(), their_labels.end(), method) == their_labels.end()) {
      throw InputError(option + ": the suite there has no '" + method + "' (" +
                       (their_labels.empty() ? "it has no finished cell" : "it has: " + joined(their_labels, ", ")) + ")");
    }
  }
  std::map<std::string, int> scene_index;  // the report's scenes
  std::vector<std::string> scenes;
  for (const CellResult& r : own) {
    if (scene_index.emplace(r.scene, r.scene_index).second) scenes.push_back(r.scene);
  }
  std::map<std::string, int> method_index;
  for (const std::string& method : their_labels) {
    if (listed(source.methods, method)) method_index[method] = (*next_method_index)++;
  }
  const fs::path their_root = fs::absolute(source.dir).lexically_normal();
  std::vector<CellResult> cells;
  for (CellResult r : theirs) {
    if (!method_index.count(r.method) || !scene_index.count(r.scene)) continue;
    std::error_code ec;
    const fs::path relative = fs::relative(their_root / r.dir, root, ec);
    // Without a relative path (none can be made), the absolute one: root / absolute is absolute.
    r.dir = (ec || relative.empty() ? their_root / r.dir : relative).string();
    r.method_index = method_index[r.method];
    r.scene_index = scene_index[r.scene];
    cells.push_back(std::move(r));
  }
  for (const std::string& method : source.methods) {
    if (std::none_of(cells.begin(), cells.end(), [&](const CellResult& r) { return r.method == method; })) {
      throw InputError(option + ": '" + method + "' has no finished cell on the scenes of this report (" +
                       (scenes.empty() ? "it has none: no cell of its own has finished" : joined(scenes, ", ")) + ")");
    }
  }
  return cells;
}

}  // namespace

std::vector<CellResult> select_cells(std::vector<CellResult> results, const ReportRequest& request) {
  const auto [scenes, methods] = known_names(results, request.dir);
  auto check = [&](const std::vector<std::string>& wanted, const std::set<std::string>& known, const char* option) {
    for (const std::string& name : wanted) {
      if (!known.count(name)) throw InputError(std::string(option) + ": the suite in " + request.dir + " has no '" + name + "'");
    }
  };
  check(request.scenes, scenes, "--scenes");
  check(request.methods, methods, "--methods");
  std::erase_if(results, [&](const CellResult& r) {
    return !listed(request.scenes, r.scene) || !listed(request.methods, r.method);
  });
  return results;
}

std::vector<CellResult> reused_cells(const ReportRequest& request, const std::vector<CellResult>& own_all,
                                     const std::vector<CellResult>& own) {
  if (request.with.empty()) return {};
  const std::set<std::string> own_methods = known_names(own_all, request.dir).second;
  std::map<std::string, std::string> named;  // label -> the --with directory that names it
  for (const ReusedCells& source : request.with) {
    for (const std::string& method : source.methods) {
      if (own_methods.count(method) && listed(request.methods, method)) {
        throw InputError("--with " + source.dir + ": the suite in " + request.dir + " has a '" + method +
                         "' too, and its rows could not be told apart from these (leave ours out with --methods)");
      }
      if (const auto [it, fresh] = named.emplace(method, source.dir); !fresh) {
        throw InputError("--with " + source.dir + ": '" + method + "' is named twice (also by --with " + it->second + ")");
      }
    }
  }
  int next_method_index = method_count(own_all, request.dir);
  std::vector<CellResult> cells;
  for (const ReusedCells& source : request.with) {
    std::vector<CellResult> more = cells_of(source, own, request.dir, &next_method_index);
    std::move(more.begin(), more.end(), std::back_inserter(cells));
  }
  return cells;
}

std::string write_sections(const std::vector<ReportSection>& sections, const std::vector<CellResult>& cells) {
  std::map<ReportSection::Takes, std::vector<CellResult>> taken;
  for (const CellResult& r : cells) {
    taken[r.locomotion ? ReportSection::Takes::kLocomotionCells : ReportSection::Takes::kPathCells].push_back(r);
  }
  std::string md;
  for (const ReportSection& section : sections) {
    const std::vector<CellResult>& of_section = taken[section.takes];
    const bool shown_without_cells = cells.empty() && section.takes == ReportSection::Takes::kPathCells;
    if (!of_section.empty() || shown_without_cells) md += section.write(of_section);
  }
  return md;
}

std::string reused_section(const ReportRequest& request, const std::vector<CellResult>& reused) {
  std::ostringstream md;
  for (const ReusedCells& source : request.with) {
    std::vector<CellResult> of_source;
    std::copy_if(reused.begin(), reused.end(), std::back_inserter(of_source),
                 [&](const CellResult& r) { return listed(source.methods, r.method); });
    std::vector<std::string> quoted_labels;
    for (const std::string& label : labels_in_order(of_source)) quoted_labels.push_back("`" + label + "`");
    md << "Rows of " << joined(quoted_labels, ", ") << " are cells of `" << source.dir << "` ("
       << report::count_of(of_source.size(), "cell") << "), read as they are, not rerun.\n\n";
  }
  return md.str();
}

}  // namespace uavbench::report
