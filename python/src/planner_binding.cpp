// The planners in Python: their registry (`uavbench planners`) and one
// planning run (`uavbench plan`), with the GIL released while planning
// (docs/python.md, "Planners, replay and tracking").
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "path_binding.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

// What a planning run gives, with the planner's resolved settings.
struct PlanOutcome {
  PlanResult result;
  std::string planner;
  std::map<std::string, std::string> settings;
};

// Settings are applied in the order given, as `--set` applies them.
using SettingValues = std::vector<std::pair<std::string, std::string>>;

std::unique_ptr<Planner> configured_planner(const std::string& name, const SettingValues& settings) {
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(name).make();
  for (const auto& [key, value] : settings) planner->settings().set(key, value, planner->name());
  return planner;
}

PlanOutcome plan(const std::string& name, const Scene& scene, double time_limit_s, std::uint64_t seed,
                 const SettingValues& settings) {
  if (!(time_limit_s > 0.0 && time_limit_s <= kMaxTimeLimitS)) {
    throw InputError("time_limit=" + format_double(time_limit_s) + ": must be > 0 and at most " + format_double(kMaxTimeLimitS) +
                     " seconds");
  }
  std::unique_ptr<Planner> planner = configured_planner(name, settings);
  PlanOutcome outcome;
  {
    py::gil_scoped_release released;
    outcome.result = planner->plan(scene, PlanBudget{time_limit_s}, seed);
  }
  outcome.planner = planner->name();
  for (const auto& [key, value] : planner->settings().values()) outcome.settings[key] = value;
  return outcome;
}

// (name, summary, [(setting, value, range, help)]) of every planner.
py::list planner_table() {
  py::list table;
  for (const PlannerRegistry::Entry& entry : PlannerRegistry::instance().entries()) {
    py::list settings;
    const std::unique_ptr<Planner> planner = entry.make();  // outlives the loop over its settings
    for (const auto& [key, setting] : planner->settings().entries()) {
      settings.append(py::make_tuple(key, setting.get(), setting.range, setting.help));
    }
    table.append(py::make_tuple(entry.name, entry.summary, settings));
  }
  return table;
}

}  // namespace

void bind_planners(py::module_& module) {
  py::class_<PlanOutcome>(module, "PlanResult", "One planning run: its status, path and times (`uavbench plan`)")
      .def_readonly("planner", &PlanOutcome::planner)
      .def_readonly("settings", &PlanOutcome::settings, "Every setting of the planner, resolved")
      .def_property_readonly("status", [](const PlanOutcome& o) { return to_string(o.result.status); },
                             "exact, approximate, timeout or invalid_problem (run.json's status)")
      .def_property_readonly("path", [](const PlanOutcome& o) { return o.result.path; })
      .def_property_readonly("planning_time_s", [](const PlanOutcome& o) { return o.result.planning_time_s; })
      .def_property_readonly("time_to_first_solution_s", [](const PlanOutcome& o) -> std::optional<double> {
        if (o.result.time_to_first_solution_s < 0.0) return std::nullopt;
        return o.result.time_to_first_solution_s;
      })
      .def_property_readonly("statistics", [](const PlanOutcome& o) { return o.result.statistics; })
      .def_property_readonly("message", [](const PlanOutcome& o) { return o.result.message; })
      .def("__repr__", [](const PlanOutcome& o) {
        return "<uavbench.PlanResult " + o.planner + ": " + to_string(o.result.status) + ", " +
               std::to_string(o.result.path.size()) + " samples>";
      });
  module.def("planner_table", &planner_table);
  module.def("plan", &plan, py::arg("planner"), py::arg("scene"), py::arg("time_limit"), py::arg("seed"), py::arg("settings"));
}

}  // namespace uavbench::python
