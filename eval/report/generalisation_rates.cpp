#include "uavbench/eval/report/generalisation_rates.hpp"

#include <cmath>
#include <limits>

#include "uavbench/core/wilson_interval.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"

namespace uavbench::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool in_part(const CellResult& c, std::size_t q, QueryPart part) {
  if (part == QueryPart::kAll) return true;
  return q < c.query_easy.size() && c.query_easy[q] == (part == QueryPart::kEasy);
}

std::string percent_number(double fraction) { return fixed(100.0 * fraction, 1); }

}  // namespace

double CleanRates::rate() const { return asked ? static_cast<double>(clean) / asked : kNaN; }

CleanRates clean_rates(const std::vector<const CellResult*>& cells, QueryPart part) {
  CleanRates rates;
  for (const CellResult* c : cells) {
    if (part != QueryPart::kAll && c->query_easy.empty()) continue;
    int clean = 0, asked = 0;
    for (std::size_t q = 0; q < c->query_clean.size(); ++q) {
      if (!in_part(*c, q, part)) continue;
      ++asked;
      clean += c->query_clean[q] ? 1 : 0;
    }
    rates.clean += clean;
    rates.asked += asked;
    if (asked) rates.seed_rates.push_back(static_cast<double>(clean) / asked);
  }
  return rates;
}

std::string pooled_rate_text(const CleanRates& rates) {
  if (!rates.asked) return "–";
  const RateInterval ci = wilson_interval(rates.clean, rates.asked);
  return percent_number(rates.rate()) + "% (" + std::to_string(rates.clean) + "/" + std::to_string(rates.asked) + ") [" +
         percent_number(ci.low) + ", " + percent_number(ci.high) + "]";
}

std::string seed_rates_text(const CleanRates& rates) {
  if (rates.seed_rates.empty()) return "–";
  if (rates.seed_rates.size() == 1) return percent_number(rates.seed_rates.front()) + "%";
  const Summary s = summarise(rates.seed_rates);
  std::string each;
  for (double r : rates.seed_rates) each.append(each.empty() ? "" : ", ").append(percent_number(r));
  return percent_number(s.mean) + " ± " + percent_number(s.std) + "% (" + each + ")";
}

std::string clean_rates_csv_header(const std::string& prefix) {
  std::string header;
  for (const char* field : {"queries", "clean", "clean_rate", "ci95_low", "ci95_high", "seed_mean", "seed_std", "seeds"}) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "," + std::string.
    header.append(",").append(prefix).append("_").append(field);
  }
  return header;
}

std::string clean_rates_csv(const CleanRates& rates) {
  const RateInterval ci = rates.asked ? wilson_interval(rates.clean, rates.asked) : RateInterval{kNaN, kNaN};
  const Summary s = summarise(rates.seed_rates);
  std::string seeds;
  for (double r : rates.seed_rates) seeds.append(seeds.empty() ? "" : ";").append(csv_number(r));
  std::string fields;
  for (const std::string& field : {std::to_string(rates.asked), std::to_string(rates.clean), csv_number(rates.rate()),
                                   csv_number(ci.low), csv_number(ci.high), csv_number(s.mean),
                                   csv_number(s.n > 1 ? s.std : kNaN), seeds}) {
    fields.append(",").append(field);
  }
  return fields;
}

}  // namespace uavbench::report
