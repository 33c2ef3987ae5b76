#include "uavbench/eval/report/path_tracking_figure.hpp"

#include <sstream>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/eval/report/gnuplot.hpp"

namespace uavbench::report {

void write_path_tracking_figure(const std::filesystem::path& tracking_csv, const std::filesystem::path& figures,
                                const std::string& name, const std::string& title) {
  // Reading the table checks the columns the plot needs before gnuplot runs.
  const CsvTable table = CsvTable::read(tracking_csv.string());
  for (const char* column : {"t", "x_ref", "y_ref", "z_ref", "yaw_ref", "x", "y", "z", "yaw", "ex", "ey", "ez", "yaw_error"}) {
    if (!table.has_column(column)) {
      throw InputError(tracking_csv.string() + ": no column '" + column + "' (not a tracking.csv of uavbench eval)");
    }
  }
  const std::string csv = quoted(tracking_csv.string());
  const std::string reference = " with lines dt 2 lw 2 lc rgb '#d62728' title 'reference'";
  const std::string vehicle = " with lines lw 1.2 lc rgb '#1f77b4' title 'hexarotor'";
  const std::string error = " with lines lw 1.2 lc rgb '#1f77b4' notitle";
  auto both = [&](const std::string& column, const std::string& label) {
    return "set ylabel '" + label + "'\nplot " + csv + " using 't':'" + column + "_ref'" + reference + ", '' using 't':'" +
           column + "'" + vehicle + "\n";
  };
  // Good tracking is millimetres: errors are drawn in mm and mrad.
  auto milli = [&](const std::string& column, const std::string& label) {
    return "set ylabel '" + label + "'\nplot " + csv + " using 't':(1000*column('" + column + "'))" + error + "\n";
  };
  std::ostringstream plot;
  plot << "set datafile separator ','\nset grid\nset key top right font ',9' samplen 2\n"
       << "set multiplot layout 4,2 columnsfirst title " << quoted(title) << " noenhanced font ',12'\nset lmargin 10\n"
       << "set format x ''\n" << both("x", "x [m]") << both("y", "y [m]") << both("z", "z [m]")
       << "set format x '%g'\nset xlabel 'time [s]'\n" << both("yaw", "yaw [rad]")
       << "unset xlabel\nset format x ''\n" << milli("ex", "e_x [mm]") << milli("ey", "e_y [mm]") << milli("ez", "e_z [mm]")
       << "set format x '%g'\nset xlabel 'time [s]'\n" << milli("yaw_error", "e_{yaw} [mrad]") << "unset multiplot\n";
  render(figures, name, "1100,900", plot.str());
}

}  // namespace uavbench::report
