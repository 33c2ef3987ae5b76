#include "uavbench/eval/queries/demonstration_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include <nlohmann/json.hpp>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/replay.hpp"

namespace uavbench::eval {

namespace {

// SplitMix64's finaliser (Steele et al. 2014): a bijection that spreads
// neighbouring inputs over the whole range.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// "demolib1" in ASCII: the library's own stream, apart from every other
// use of a run seed.
constexpr std::uint64_t kLibraryStream = 0x64656d6f6c696231ULL;
constexpr std::uint64_t kTopBit = std::uint64_t{1} << 63;

const char* const kEntryColumns[] = {
    "index",         "query_seed",     "x",           "y",           "z",
    "psi",           "psi_dot",        "goal_x",      "goal_y",      "status",
    "kept",          "planning_time_s", "return",     "landed",      "clean",
    "collided",      "steps",          "min_clearance", "first_planner", "first_status",
    "first_time_s",  "first_return",   "first_clean", "second_planner", "second_status",
    "second_time_s", "second_return",  "second_clean", "message",    "wall_s"};

// Blank: not measured; "inf": no obstacle to be near (as queries.csv).
std::string number_field(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_double(v);
}

// A planner's message in one CSV field: no separators, quotes or line breaks.
std::string text_field(std::string text) {
  for (char& c : text) {
    if (c == ',' || c == '\n' || c == '\r') c = ';';
    if (c == '"') c = '\'';
  }
  return text;
}

std::string row_error(const CsvTable& table, std::size_t row, const std::string& why) {
  return table.origin() + ":" + std::to_string(table.line_number(row)) + ": " + why;
}

bool flag_of(const CsvTable& table, std::size_t row, const char* column) {
  const std::string& text = table.text(row, column);
  if (text != "0" && text != "1") throw InputError(row_error(table, row, std::string("column '") + column + "' must be 0 or 1, got '" + text + "'"));
  return text == "1";
}

double measured_of(const CsvTable& table, std::size_t row, const char* column) {
  if (table.text(row, column) == "inf") return INFINITY;
  return table.number_or_blank(row, column).value_or(kNotMeasured);
}

std::uint64_t seed_of(const CsvTable& table, std::size_t row) {
  const std::string& text = table.text(row, "query_seed");
  std::size_t used = 0;
  std::uint64_t value = 0;
  try {
    value = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError(row_error(table, row, "query_seed '" + text + "' is not a whole number"));
  return value;
}

std::string stage_fields(const TeacherStage& stage) {
  return stage.planner + ',' + stage.status + ',' + number_field(stage.planning_time_s) + ',' +
         number_field(stage.total_return) + ',' + (stage.clean ? "1" : "0");
}

TeacherStage stage_of(const CsvTable& table, std::size_t row, const std::string& prefix) {
  TeacherStage stage;
  stage.planner = table.text(row, prefix + "_planner");
  stage.status = table.text(row, prefix + "_status");
  stage.planning_time_s = measured_of(table, row, (prefix + "_time_s").c_str());
  stage.total_return = measured_of(table, row, (prefix + "_return").c_str());
  stage.clean = flag_of(table, row, (prefix + "_clean").c_str());
  return stage;
}

// "000042.csv" -> 42; -1 for any other name (temporaries, strays).
int index_of_name(const std::string& name) {
  constexpr std::string_view kSuffix = ".csv";
  if (name.size() != 6 + kSuffix.size() || name.compare(6, kSuffix.size(), kSuffix) != 0) return -1;
  int index = 0;
  for (int i = 0; i < 6; ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    index = index * 10 + (name[i] - '0');
  }
  return index;
}

std::string index_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.csv", index);
  return name;
}

}  // namespace

std::uint64_t library_query_seed(std::uint64_t seed, int index) {
  return mix(mix(seed ^ kLibraryStream) + static_cast<std::uint64_t>(index)) | kTopBit;
}

Query library_query(const Scene& scene, std::uint64_t seed, int index) {
  Query query = draw_queries(scene, 1, library_query_seed(seed, index)).front();
  query.id = index;
  return query;
}

void check_library_query(const LibraryEntry& entry, const Scene& scene, std::uint64_t seed, const std::string& origin) {
  const Query drawn = library_query(scene, seed, entry.index);
  if (drawn.start != entry.query.start || drawn.goal != entry.query.goal) {
    throw InputError(origin + ": its query is not the one scene '" + scene.name +
                     "' draws for it (was the scene file changed since the library was made?)");
  }
}

std::filesystem::path library_manifest_file(const std::filesystem::path& dir) { return dir / "library.json"; }
std::filesystem::path library_entry_file(const std::filesystem::path& dir, int index) { return dir / "entries" / index_name(index); }
std::filesystem::path library_path_file(const std::filesystem::path& dir, int index) { return dir / "paths" / index_name(index); }
std::filesystem::path library_entries_file(const std::filesystem::path& dir) { return dir / "entries.csv"; }

std::string library_manifest_text(const LibraryManifest& manifest) {
  nlohmann::json j;
  j["version"] = manifest.version;
  j["scene"] = manifest.scene;
  j["scene_source"] = manifest.scene_source;
  j["teacher"] = manifest.teacher;
  j["seed"] = manifest.seed;
  j["count"] = manifest.count;
  j["uavbench_version"] = manifest.uavbench_version;
  return cell_file_text(j);
}

LibraryManifest read_library_manifest(const std::filesystem::path& dir) {
  const std::string file = library_manifest_file(dir).string();
  if (!std::filesystem::exists(file)) throw InputError(file + ": no library manifest (not a library made by `uavbench demos`)");
  LibraryManifest manifest;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file));
    manifest.version = j.at("version").get<int>();
    if (manifest.version != kDemonstrationLibraryVersion) {
      throw InputError(file + ": library version " + std::to_string(manifest.version) + ", this uavbench reads version " +
                       std::to_string(kDemonstrationLibraryVersion));
    }
    manifest.scene = j.at("scene").get<std::string>();
    manifest.scene_source = j.at("scene_source").get<std::string>();
    manifest.teacher = j.at("teacher").get<std::string>();
    manifest.seed = j.at("seed").get<std::uint64_t>();
    manifest.count = j.at("count").get<int>();
    manifest.uavbench_version = j.value("uavbench_version", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not a library manifest (" + e.what() + ")");
  }
  return manifest;
}

std::string library_entries_csv(const std::vector<LibraryEntry>& entries) {
  std::string text;
  for (const char* column : kEntryColumns) text += std::string(text.empty() ? "" : ",") + column;
  text += '\n';
  for (const LibraryEntry& e : entries) {
    text += std::to_string(e.index) + ',' + std::to_string(e.query_seed);
    for (double v : {e.query.start.x, e.query.start.y, e.query.start.z, e.query.start.psi, e.query.start.psi_dot, e.query.goal.x,
                     e.query.goal.y}) {
      text += ',' + format_double(v);
    }
    text += ',' + e.status + ',' + e.kept + ',' + number_field(e.planning_time_s) + ',' + number_field(e.total_return) + ',' +
            (e.landed ? "1" : "0") + ',' + (e.clean ? "1" : "0") + ',' + (e.collided ? "1" : "0") + ',' +
            std::to_string(e.steps) + ',' + number_field(e.min_clearance) + ',' + stage_fields(e.first) + ',' +
            stage_fields(e.second) + ',' + text_field(e.message) + ',' + number_field(e.wall_s) + '\n';
  }
  return text;
}

std::vector<LibraryEntry> parse_library_entries_csv(const std::string& text, const std::string& origin) {
  const CsvTable table = CsvTable::parse(text, origin);
  for (const char* column : kEntryColumns) {
    if (!table.has_column(column)) throw InputError(origin + ":1: missing column '" + column + "'");
  }
  std::vector<LibraryEntry> entries;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    LibraryEntry e;
    e.index = static_cast<int>(table.number(row, "index"));
    e.query_seed = seed_of(table, row);
    e.query.id = e.index;
    e.query.start = {table.number(row, "x"), table.number(row, "y"), table.number(row, "z"), table.number(row, "psi"),
                     table.number(row, "psi_dot")};
    e.query.goal = {table.number(row, "goal_x"), table.number(row, "goal_y")};
    e.status = table.text(row, "status");
    e.kept = table.text(row, "kept");
    e.planning_time_s = table.number(row, "planning_time_s");
    e.total_return = measured_of(table, row, "return");
    e.landed = flag_of(table, row, "landed");
    e.clean = flag_of(table, row, "clean");
    e.collided = flag_of(table, row, "collided");
    e.steps = static_cast<int>(table.number(row, "steps"));
    e.min_clearance = measured_of(table, row, "min_clearance");
    e.first = stage_of(table, row, "first");
    e.second = stage_of(table, row, "second");
    e.message = table.text(row, "message");
    e.wall_s = measured_of(table, row, "wall_s");
    if (e.clean && e.kept.empty()) throw InputError(row_error(table, row, "a clean entry names no kept planner"));
    entries.push_back(e);
  }
  return entries;
}

void write_library_entry(const std::filesystem::path& dir, const LibraryEntry& entry, const Path& path) {
  std::filesystem::create_directories(dir / "entries");
  if (entry.clean) {
    std::filesystem::create_directories(dir / "paths");
    write_file_atomically(library_path_file(dir, entry.index).string(), path_csv(path));
  }
  write_file_atomically(library_entry_file(dir, entry.index).string(), library_entries_csv({entry}));
}

std::vector<int> library_entry_indices(const std::filesystem::path& dir) {
  std::vector<int> indices;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir / "entries", ec)) return indices;
  for (const auto& file : std::filesystem::directory_iterator(dir / "entries")) {
    const int index = index_of_name(file.path().filename().string());
    if (index >= 0 && file.is_regular_file()) indices.push_back(index);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

std::vector<LibraryEntry> read_library_entries(const std::filesystem::path& dir, int below) {
  const LibraryManifest manifest = read_library_manifest(dir);
  std::vector<LibraryEntry> entries;
  for (int index : library_entry_indices(dir)) {
    if (below > 0 && index >= below) break;  // ascending
    const std::string file = library_entry_file(dir, index).string();
    const std::vector<LibraryEntry> rows = parse_library_entries_csv(read_file(file), file);
    if (rows.size() != 1) throw InputError(file + ": an entry file holds one row, this one " + std::to_string(rows.size()));
    const LibraryEntry& entry = rows.front();
    if (entry.index != index || entry.query_seed != library_query_seed(manifest.seed, index)) {
      throw InputError(file + ": not entry " + std::to_string(index) + " of this library (seed " + std::to_string(manifest.seed) +
                       "): its index or query seed differ");
    }
    entries.push_back(entry);
  }
  return entries;
}

std::vector<LibraryDemonstration> read_library_demonstrations(const std::filesystem::path& dir, const Scene& scene,
                                                              int below) {
  const LibraryManifest manifest = read_library_manifest(dir);
  if (manifest.scene != scene.name) {
    throw InputError(library_manifest_file(dir).string() + ": a library of scene '" + manifest.scene + "', not of '" + scene.name + "'");
  }
  std::vector<LibraryDemonstration> demonstrations;
  for (const LibraryEntry& entry : read_library_entries(dir, below)) {
    if (!entry.clean) continue;
    check_library_query(entry, scene, manifest.seed, library_entry_file(dir, entry.index).string());
    const std::string file = library_path_file(dir, entry.index).string();
    LibraryDemonstration demonstration{entry.query, read_path_csv(file), entry.index, entry.planning_time_s};
    if (demonstration.path.empty()) throw InputError(file + ": the path of a clean entry has no states");
    check_path_for_scene(demonstration.path, scene_for_query(scene, entry.query), file);
    demonstrations.push_back(std::move(demonstration));
  }
  return demonstrations;
}

}  // namespace uavbench::eval
