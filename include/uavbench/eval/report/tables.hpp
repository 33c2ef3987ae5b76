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

// One Markdown table; `rows` are already formatted cells. The first column
// is left-aligned, the others right-aligned.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace uavbench::report
