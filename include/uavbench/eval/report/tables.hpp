#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace uavbench::report {

// "k/n".
std::string fraction(int k, std::size_t n);

// A number for a CSV table: round-trip digits, empty when not measured,
// "inf"/"-inf" for infinities.
std::string csv_number(double v);
// A text field for a CSV table: quoted, its quotes doubled (RFC 4180), so
// that commas and quotes inside it (a path, a list) stay in the one field.
std::string csv_text(const std::string& text);

// A time in the unit that reads best ("0.55 ms", "1.2 s"); "–" when not measured.
std::string duration(double s);

// Queries after which training time `paid_s` is repaid by answering in
// `policy_s` instead of `planner_s` per query; infinite when the planner
// answers as fast or faster. As text: "never" for infinite, "–" for NaN;
// in a CSV field: "never" or the number.
double break_even_queries(double paid_s, double planner_s, double policy_s);
std::string break_even_text(double queries);
std::string break_even_csv(double queries);

// One Markdown table; `rows` are already formatted cells. The first column
// is left-aligned, the others right-aligned.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace uavbench::report
