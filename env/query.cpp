#include "uavbench/env/query.hpp"

#include <random>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

namespace {

// mt19937_64's output is fixed by the standard, the distributions are not:
// the uniform draw is spelled out so that a query file is the same with any
// standard library.
double draw(const Range& r, std::mt19937_64& rng) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return r.is_fixed() ? r.lo : r.lo + (r.hi - r.lo) * unit;
}

const char* const kColumns[] = {"query", "x", "y", "z", "psi", "psi_dot", "goal_x", "goal_y"};

}  // namespace

bool is_randomised(const Scene& scene) { return !scene.start.is_fixed() || !scene.goal.is_fixed(); }

std::vector<Query> draw_queries(const Scene& scene, int count, std::uint64_t seed) {
  if (count < 1) throw InputError("queries: the count must be at least 1, got " + std::to_string(count));
  if (!is_randomised(scene)) {
    throw InputError("scene '" + scene.name + "' has one start and one goal: there are no queries to draw (use a randomised scene, e.g. env1-random)");
  }
  // One generator, queries drawn in order: the first n of a longer set are the set of n.
  std::mt19937_64 rng(seed);
  std::vector<Query> queries;
  const StartSpec& s = scene.start;
  for (int i = 0; i < count; ++i) {
    Query q;
    q.id = i;
    q.start = {draw(s.x, rng), draw(s.y, rng), draw(s.z, rng), draw(s.psi, rng), draw(s.psi_dot, rng)};
    q.goal = {draw(scene.goal.x, rng), draw(scene.goal.y, rng)};
    queries.push_back(q);
  }
  return queries;
}

std::string queries_csv(const std::vector<Query>& queries) {
  std::string text;
  for (const char* column : kColumns) text += std::string(text.empty() ? "" : ",") + column;
  text += '\n';
  for (const Query& q : queries) {
    text += std::to_string(q.id);
    for (double v : {q.start.x, q.start.y, q.start.z, q.start.psi, q.start.psi_dot, q.goal.x, q.goal.y}) {
      text += ',';
      text += format_double(v);
    }
    text += '\n';
  }
  return text;
}

namespace {

std::vector<Query> queries_from_table(const CsvTable& table) {
  const std::string& origin = table.origin();
  for (const char* column : kColumns) {
    if (!table.has_column(column)) {
      throw InputError(origin + ":1: missing column '" + column +
                       "' (a query file has query,x,y,z,psi,psi_dot,goal_x,goal_y; `uavbench queries` writes one)");
    }
  }
  if (table.rows() == 0) throw InputError(origin + ": no queries after the header");
  std::vector<Query> queries;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    auto v = [&](const char* column) { return table.number(row, column); };
    Query q;
    const double id = v("query");
    if (id != static_cast<double>(row)) {
      throw InputError(origin + ":" + std::to_string(table.line_number(row)) + ": column 'query' is " + format_double(id) +
                       ", expected " + std::to_string(row) + " (queries are numbered 0, 1, ... in order)");
    }
    q.id = static_cast<int>(row);
    q.start = {v("x"), v("y"), v("z"), v("psi"), v("psi_dot")};
    q.goal = {v("goal_x"), v("goal_y")};
    queries.push_back(q);
  }
  return queries;
}

}  // namespace

std::vector<Query> read_queries_csv(const std::string& file) { return queries_from_table(CsvTable::read(file)); }

std::vector<Query> parse_queries_csv(const std::string& text, const std::string& origin) {
  return queries_from_table(CsvTable::parse(text, origin));
}

void check_queries_for_scene(const std::vector<Query>& queries, const Scene& scene, const std::string& origin) {
  for (const Query& q : queries) {
    const std::pair<const char*, std::pair<double, Range>> fields[] = {
        {"x", {q.start.x, scene.start.x}},           {"y", {q.start.y, scene.start.y}},
        {"z", {q.start.z, scene.start.z}},           {"psi", {q.start.psi, scene.start.psi}},
        {"psi_dot", {q.start.psi_dot, scene.start.psi_dot}}, {"goal_x", {q.goal.x, scene.goal.x}},
        {"goal_y", {q.goal.y, scene.goal.y}}};
    for (const auto& [name, value_and_range] : fields) {
      const auto& [value, range] = value_and_range;
      if (!range.contains_to_rounding(value)) {
        throw InputError(origin + ": query " + std::to_string(q.id) + ": " + name + " = " + format_double(value) +
                         " is outside [" + format_double(range.lo) + ", " + format_double(range.hi) + "] of scene '" +
                         scene.name + "' (give the scene the queries were drawn from)");
      }
    }
  }
}

Scene scene_for_query(const Scene& scene, const Query& query) {
  Scene fixed = scene;
  fixed.start = {Range::fixed(query.start.x), Range::fixed(query.start.y), Range::fixed(query.start.z),
                 Range::fixed(query.start.psi), Range::fixed(query.start.psi_dot)};
  fixed.goal = {Range::fixed(query.goal.x), Range::fixed(query.goal.y)};
  return fixed;
}

}  // namespace uavbench
