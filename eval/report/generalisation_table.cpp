#include "uavbench/eval/report/generalisation_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/report/generalisation_rates.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"
#include "uavbench/eval/report/time_profile.hpp"

namespace uavbench::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MethodCells {
  std::string method, kind;
  std::vector<const CellResult*> cells;
};

double mean_of(const std::vector<double>& values) { return summarise(values).mean; }

int clean_count(const CellResult& c) { return static_cast<int>(std::count(c.query_clean.begin(), c.query_clean.end(), true)); }

double clean_rate(const CellResult& c) {
  return c.query_clean.empty() ? kNaN : static_cast<double>(clean_count(c)) / static_cast<double>(c.query_clean.size());
}

// Per query, the mean return of the method's cells that answered it.
std::vector<double> per_query_mean(const MethodCells& m, std::size_t queries) {
  std::vector<double> means(queries, kNaN);
  for (std::size_t q = 0; q < queries; ++q) {
    std::vector<double> values;
    for (const CellResult* c : m.cells) {
      if (q < c->query_returns.size()) values.push_back(c->query_returns[q]);
    }
    means[q] = mean_of(values);
  }
  return means;
}

// Per query, whether every one of `cells` landed it clean.
std::vector<bool> clean_in_every_cell(const std::vector<const CellResult*>& cells, std::size_t queries) {
  std::vector<bool> clean(queries, true);
  for (std::size_t q = 0; q < queries; ++q) {
    for (const CellResult* c : cells) clean[q] = clean[q] && q < c->query_clean.size() && c->query_clean[q];
  }
  return clean;
}

// The cell's mean return relative to the reference's, over the queries
// both answered (and, given `only`, only those it marks): (R - R_ref) / |R_ref|.
double relative_to(const CellResult& c, const std::vector<double>& reference, const std::vector<bool>* only = nullptr) {
  std::vector<double> ours, theirs;
  for (std::size_t q = 0; q < c.query_returns.size() && q < reference.size(); ++q) {
    if (std::isnan(c.query_returns[q]) || std::isnan(reference[q])) continue;
    if (only && !(q < only->size() && (*only)[q])) continue;
    ours.push_back(c.query_returns[q]);
    theirs.push_back(reference[q]);
  }
  const double r = mean_of(theirs);
  return ours.empty() ? kNaN : (mean_of(ours) - r) / std::abs(r);
}

std::string percent(double fraction, int decimals) {
  if (std::isnan(fraction)) return "–";
  return fixed(100.0 * fraction, decimals) + "%";
}

std::string signed_percent(double fraction) {
  if (std::isnan(fraction)) return "–";
  return (fraction >= 0 ? "+" : "−") + fixed(100.0 * std::abs(fraction), 2) + "%";
}

double mean_answer_s(const MethodCells& m) {
  std::vector<double> times;
  for (const CellResult* c : m.cells) times.insert(times.end(), c->query_answer_s.begin(), c->query_answer_s.end());
  return mean_of(times);
}

// Every learner against every planner, not only the reference: the issue's
// bars name a planner (NLopt), and which planner is the reference depends
// on which cells have finished.
std::string versus_planners_table(const std::string& scene, const std::vector<MethodCells>& methods,
                                  std::size_t queries, std::string* csv) {
  std::vector<std::vector<std::string>> rows;
  for (const MethodCells& learner : methods) {
    if (learner.kind != "learner") continue;
    for (const MethodCells& planner : methods) {
      if (planner.kind != "planner") continue;
      const std::vector<double> planner_returns = per_query_mean(planner, queries);
      const double planner_s = mean_answer_s(planner);
      std::string by_seed, clean_by_seed;
      std::vector<double> relative, paid;
      for (const CellResult* c : learner.cells) {
        const double vs = relative_to(*c, planner_returns);
        // Where both land clean, neither side's failures weigh on its mean.
        std::vector<const CellResult*> both_sides = planner.cells;
        both_sides.push_back(c);
        const std::vector<bool> both_clean = clean_in_every_cell(both_sides, queries);
        const double vs_clean = relative_to(*c, planner_returns, &both_clean);
        const long both = std::count(both_clean.begin(), both_clean.end(), true);
        const double policy_s = mean_of(c->query_answer_s);
        const double training_s = c->compute_time_s();
        relative.push_back(vs);
        paid.push_back(training_s);
        by_seed += (by_seed.empty() ? "" : ", ") + signed_percent(vs);
        clean_by_seed += (clean_by_seed.empty() ? "" : ", ") + signed_percent(vs_clean) + " (" + std::to_string(both) + ")";
        *csv += scene + "," + learner.method + "," + std::to_string(c->seed) + "," + planner.method + "," +
                csv_number(vs) + "," + std::to_string(both) + "," + csv_number(vs_clean) + "," +
                csv_number(planner_s) + "," + csv_number(policy_s) + "," + csv_number(training_s) + "," +
                break_even_csv(break_even_queries(training_s, planner_s, policy_s)) + "\n";
      }
      const double worst = relative.empty() ? kNaN : *std::min_element(relative.begin(), relative.end());
      rows.push_back({learner.method, planner.method, by_seed, signed_percent(worst), clean_by_seed, duration(planner_s),
                      break_even_text(break_even_queries(mean_of(paid), planner_s, mean_answer_s(learner)))});
    }
  }
  if (rows.empty()) return "";
  return "Learners against each planner: the mean return on the queries both answered, relative to the planner's, "
         "then the same on the queries both landed clean (how many, in brackets: there a failure of either side "
         "pulls no mean down); break-even from the mean training time and the mean times per query.\n\n" +
         markdown_table({"learner", "planner", "vs planner, seed by seed", "worst seed", "where both land clean",
                         "planner's mean time per query", "break-even [queries]"},
                        rows) +
         "\n";
}

// The clean landings of all, the easy and the hard queries of `cells`.
struct PartRates {
  CleanRates all, easy, hard;
};

PartRates part_rates(const std::vector<const CellResult*>& cells) {
  return {clean_rates(cells, QueryPart::kAll), clean_rates(cells, QueryPart::kEasy), clean_rates(cells, QueryPart::kHard)};
}

std::string rates_header() {
  return clean_rates_csv_header("all") + clean_rates_csv_header("easy") + clean_rates_csv_header("hard");
}

std::string rates_csv(const PartRates& r) { return clean_rates_csv(r.all) + clean_rates_csv(r.easy) + clean_rates_csv(r.hard); }

// How many of the scene's queries are easy, from the first cell that has the split.
std::string split_sentence(const std::vector<MethodCells>& methods) {
  for (const MethodCells& m : methods) {
    for (const CellResult* c : m.cells) {
      if (c->query_easy.empty()) continue;
      const long easy = std::count(c->query_easy.begin(), c->query_easy.end(), true);
      return std::to_string(easy) + " of the " + std::to_string(c->query_easy.size()) +
             " queries are easy (the straight segment or the shortest Dubins curve from the start lands clean), " +
             std::to_string(static_cast<long>(c->query_easy.size()) - easy) + " hard";
    }
  }
  return "the easy/hard split is unknown (the scene does not load by its name)";
}

// Per method: pooled rates with their 95% Wilson interval, and the seeds'
// rates (mean ± std, each), for all, the easy and the hard queries.
std::string rates_table(const std::vector<MethodCells>& methods) {
  std::vector<std::vector<std::string>> rows;
  for (const MethodCells& m : methods) {
    const PartRates r = part_rates(m.cells);
    rows.push_back({m.method, count_of(m.cells.size(), "seed"), pooled_rate_text(r.all), seed_rates_text(r.all),
                    pooled_rate_text(r.easy), seed_rates_text(r.easy), pooled_rate_text(r.hard), seed_rates_text(r.hard)});
  }
  return "Clean landings with the seed as the unit and on the easy and the hard queries; " + split_sentence(methods) +
         ". *Pooled*: every query of every seed, with its 95% Wilson interval in brackets; *seeds*: mean ± std of the "
         "seeds' rates, then each seed's.\n\n" +
         markdown_table({"method", "seeds", "all: pooled [95% CI]", "all: seeds", "easy: pooled [95% CI]", "easy: seeds",
                         "hard: pooled [95% CI]", "hard: seeds"},
                        rows) +
         "\n";
}

// A learner cell's answers with its fallback, as a cell of its own method
// LABEL+fallback: its time per query includes the planner's, and so does
// its compute (training and every teacher second, issue 45 point 8).
CellResult fallback_cell(const CellResult& learner) {
  CellResult c = learner;
  c.method = learner.method + "+fallback";
  c.query_returns = learner.fallback->returns;
  c.query_clean = learner.fallback->clean;
  c.query_answer_s = learner.fallback->answer_s;
  c.query_track_rms = learner.fallback->track_rms;
  c.fallback_planning_s = std::isnan(learner.fallback->planner_s_total) ? 0.0 : learner.fallback->planner_s_total;
  c.fallback.reset();
  return c;
}

}  // namespace

std::vector<CellResult> with_fallback_cells(const std::vector<CellResult>& results) {
  std::vector<CellResult> out, pending;
  for (std::size_t i = 0; i < results.size(); ++i) {
    out.push_back(results[i]);
    if (results[i].fallback) pending.push_back(fallback_cell(results[i]));
    const bool last_of_method = i + 1 == results.size() || results[i + 1].scene != results[i].scene ||
                                results[i + 1].method != results[i].method;
    if (last_of_method) {
      out.insert(out.end(), pending.begin(), pending.end());
      pending.clear();
    }
  }
  return out;
}

namespace {

// The tables of the scenes' query file `file_number` (1: queries/, the
// suite's first file, whose section reads as it did before a scene could
// have several; K > 1: queries-K/, headed by the file's name).
std::string query_file_section(const std::vector<CellResult>& suite_results, std::size_t file_number, GeneralisationCsv* tables) {
  const std::vector<CellResult> results = with_fallback_cells(suite_results);
  std::string* csv = &tables->methods;
  std::string* seeds_csv = &tables->seeds;
  std::string* versus_csv = &tables->versus_planners;
  csv->clear();
  seeds_csv->clear();
  versus_csv->clear();
  tables->time_profiles.clear();
  tables->time_profile_break_even.clear();
  std::vector<std::string> scenes;
  for (const CellResult& r : results) {
    if (r.has_queries && std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  }
  if (scenes.empty()) return "";
  *csv = "scene,method,kind,cells,queries,clean_rate,clean_rate_worst_seed,mean_return,mean_gap_to_best,"
         "return_vs_reference,reference,answer_s_median,answer_s_p95,track_rms_pos_mean,paid_s,break_even_queries" +
         rates_header() + "\n";
  *seeds_csv = "scene,method,seed,queries,clean,clean_rate,mean_return,return_vs_reference,answer_s_median,training_s" +
               rates_header() + "\n";
  *versus_csv = "scene,learner,seed,planner,return_vs_planner,both_clean,return_vs_planner_both_clean,"
                "planner_answer_s_mean,policy_answer_s_mean,training_s,break_even_queries\n";
  std::ostringstream md;
  if (file_number > 1) {
    md << "## Generalisation on query file " << file_number << " of each scene\n\n"
       << "The same cells answered the scene's query file " << file_number << " (the suite's `queries:` list; "
       << kQueriesStep << "-" << file_number << "/ in each cell): the tables of the first file's section, on these queries.\n\n";
  } else {
  md << "## Generalisation: one policy for every query, against a planner per query\n\n"
        "Every method answered the same held-out queries (start, goal) of the scene. A policy answers with one flight "
        "(its time: the flight's forward passes and steps); a planner plans each query anew (its time: the planning "
        "time). Every answer is replayed in the scene fixed at its query and tracked by the hexarotor. Rates and means "
        "pool the method's seeds; *gap to best* is the mean, over the queries a cell answered, of the best return any "
        "cell gave to that query minus the cell's; *vs reference* compares the mean return with the reference "
        "planner's on the queries both answered. *Paid* is the training time (with its demonstrations' planning) or "
        "the planning time of all queries; *break-even* is the number of queries after which a learner's training is "
        "repaid by answering faster than the reference planner (training time / (planner's mean time per query − "
        "policy's)). Break-even counts time only: it does not ask whether the learner's answers are as good, "
        "which the columns before it say.\n\n";
  }
  if (results.size() > suite_results.size() && file_number == 1) {
    md << "A learner with a fallback has a second row, *LABEL+fallback*: a planner answered where its flight did not "
          "land clean, and its time per query (flight, replay and planning) and its paid time (training and every "
          "planner second) count the planner.\n\n";
  }
  for (const std::string& scene : scenes) {
    std::vector<MethodCells> methods;
    std::size_t queries = 0;
    for (const CellResult& r : results) {
      if (r.scene != scene || !r.has_queries) continue;
      auto it = std::find_if(methods.begin(), methods.end(), [&](const MethodCells& m) { return m.method == r.method; });
      if (it == methods.end()) {
        methods.push_back({r.method, r.kind, {}});
        it = methods.end() - 1;
      }
      it->cells.push_back(&r);
      queries = std::max(queries, r.query_returns.size());
    }
    // The best answer to each query, from any cell.
    std::vector<double> best(queries, -std::numeric_limits<double>::infinity());
    for (const MethodCells& m : methods) {
      for (const CellResult* c : m.cells) {
        for (std::size_t q = 0; q < c->query_returns.size(); ++q) {
          if (!std::isnan(c->query_returns[q])) best[q] = std::max(best[q], c->query_returns[q]);
        }
      }
    }
    // The reference planner: most clean landings, then the higher mean return.
    const MethodCells* reference = nullptr;
    auto score = [](const MethodCells& m) {
      int clean = 0;
      std::vector<double> returns;
      for (const CellResult* c : m.cells) {
        clean += clean_count(*c);
        for (double v : c->query_returns) returns.push_back(v);
      }
      return std::make_pair(clean, mean_of(returns));
    };
    for (const MethodCells& m : methods) {
      if (m.kind == "planner" && (!reference || score(m) > score(*reference))) reference = &m;
    }
    const std::vector<double> reference_returns = reference ? per_query_mean(*reference, queries) : std::vector<double>{};
    const double reference_time = reference ? mean_answer_s(*reference) : kNaN;

    std::vector<std::vector<std::string>> rows, seed_rows;
    for (const MethodCells& m : methods) {
      std::vector<double> rates, returns, gaps, relative, times, tracking, paid;
      int clean = 0, asked = 0;
      for (const CellResult* c : m.cells) {
        rates.push_back(clean_rate(*c));
        clean += clean_count(*c);
        asked += static_cast<int>(c->query_clean.size());
        for (std::size_t q = 0; q < c->query_returns.size(); ++q) {
          returns.push_back(c->query_returns[q]);
          if (!std::isnan(c->query_returns[q])) gaps.push_back(best[q] - c->query_returns[q]);
        }
        relative.push_back(reference ? relative_to(*c, reference_returns) : kNaN);
        times.insert(times.end(), c->query_answer_s.begin(), c->query_answer_s.end());
        tracking.insert(tracking.end(), c->query_track_rms.begin(), c->query_track_rms.end());
        paid.push_back(m.kind == "learner" ? c->compute_time_s() : c->queries_answer_s_total);
      }
      const double rate = asked ? static_cast<double>(clean) / asked : kNaN;
      const double worst = rates.empty() ? kNaN : *std::min_element(rates.begin(), rates.end());
      const double paid_s = mean_of(paid);
      const double break_even =
          m.kind == "learner" && reference ? break_even_queries(paid_s, reference_time, mean_of(times)) : kNaN;
      const bool is_reference = reference && &m == reference;
      const PartRates part = part_rates(m.cells);
      rows.push_back({m.method + (is_reference ? " (reference)" : ""), count_of(m.cells.size(), "seed"),
                      pooled_rate_text(part.all),
                      percent(worst, 1), fixed(mean_of(returns), 3), fixed(mean_of(gaps), 3),
                      is_reference ? "0" : signed_percent(mean_of(relative)), duration(eval::quantile(times, 0.5)),
                      duration(eval::quantile(times, 0.95)), fixed(mean_of(tracking) * 100, 3), duration(paid_s),
                      break_even_text(break_even)});
      *csv += scene + "," + m.method + "," + m.kind + "," + std::to_string(m.cells.size()) + "," + std::to_string(asked) +
              "," + csv_number(rate) + "," + csv_number(worst) + "," + csv_number(mean_of(returns)) + "," +
              csv_number(mean_of(gaps)) + "," + csv_number(mean_of(relative)) + "," + (reference ? reference->method : "") +
              "," + csv_number(eval::quantile(times, 0.5)) + "," + csv_number(eval::quantile(times, 0.95)) + "," +
              csv_number(mean_of(tracking)) + "," + csv_number(paid_s) + "," +
              break_even_csv(break_even) + rates_csv(part) + "\n";
      if (m.kind != "learner") continue;
      for (const CellResult* c : m.cells) {
        std::vector<double> cell_returns(c->query_returns.begin(), c->query_returns.end());
        const double vs = reference ? relative_to(*c, reference_returns) : kNaN;
        const PartRates seed_part = part_rates({c});
        seed_rows.push_back({m.method, std::to_string(c->seed), pooled_rate_text(seed_part.all),
                             pooled_rate_text(seed_part.easy), pooled_rate_text(seed_part.hard),
                             fixed(mean_of(cell_returns), 3), signed_percent(vs),
                             duration(eval::quantile(c->query_answer_s, 0.5)), duration(c->compute_time_s())});
        *seeds_csv += scene + "," + m.method + "," + std::to_string(c->seed) + "," + std::to_string(c->query_clean.size()) +
                      "," + std::to_string(clean_count(*c)) + "," + csv_number(clean_rate(*c)) + "," +
                      csv_number(mean_of(cell_returns)) + "," + csv_number(vs) + "," +
                      csv_number(eval::quantile(c->query_answer_s, 0.5)) + "," + csv_number(c->compute_time_s()) +
                      rates_csv(seed_part) + "\n";
      }
    }
    md << "### " << scene;
    if (file_number > 1) md << ": " << std::filesystem::path(methods.front().cells.front()->query_file).filename().string();
    md << "\n\n"
       << queries << " queries" << (reference ? "; reference planner: " + reference->method : "; no planner answered them")
       << ".\n\n"
       << markdown_table({"method", "seeds", "clean landings [95% CI]", "worst seed", "mean return", "gap to best", "vs reference",
                          "time per query (median)", "p95", "tracking RMS [cm]", "paid", "break-even [queries]"},
                         rows)
       << "\n"
       << rates_table(methods);
    if (!seed_rows.empty()) {
      md << "Learners seed by seed:\n\n"
         << markdown_table({"learner", "seed", "clean landings [95% CI]", "easy", "hard", "mean return", "vs reference", "time per query", "training"},
                           seed_rows)
         << "\n";
    }
    md << versus_planners_table(scene, methods, queries, versus_csv);
    std::vector<const CellResult*> scene_cells;
    for (const MethodCells& m : methods) scene_cells.insert(scene_cells.end(), m.cells.begin(), m.cells.end());
    md << time_profile_section(scene, scene_cells, &tables->time_profiles, &tables->time_profile_break_even);
  }
  if (!tables->time_profiles.empty()) {
    tables->time_profiles = time_profile_csv_header() + tables->time_profiles;
    tables->time_profile_break_even = time_profile_break_even_csv_header() + tables->time_profile_break_even;
  }
  return md.str();
}

}  // namespace

std::vector<CellResult> cells_on_query_file(const std::vector<CellResult>& results, std::size_t file_number) {
  if (file_number <= 1) return results;
  std::vector<CellResult> cells;
  for (const CellResult& r : results) {
    if (r.further_query_files.size() >= file_number - 1) cells.push_back(r.further_query_files[file_number - 2]);
  }
  return cells;
}

std::size_t query_file_count(const std::vector<CellResult>& results) {
  std::size_t files = 0;
  for (const CellResult& r : results) {
    if (r.has_queries) files = std::max(files, 1 + r.further_query_files.size());
  }
  return files;
}

std::string generalisation_section(const std::vector<CellResult>& suite_results, GeneralisationCsv* tables) {
  std::string md = query_file_section(suite_results, 1, tables);
  tables->further.assign(query_file_count(suite_results) > 1 ? query_file_count(suite_results) - 1 : 0, {});
  for (std::size_t k = 2; k <= tables->further.size() + 1; ++k) {
    md += query_file_section(cells_on_query_file(suite_results, k), k, &tables->further[k - 2]);
  }
  return md;
}

}  // namespace uavbench::report
