#include "uavbench/eval/report/gnuplot.hpp"

#include <cstdlib>
#include <system_error>
#include <utility>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/subprocess.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string plot_command(const std::vector<std::string>& series) {
  std::string plot = "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) plot += (i ? ", " : "") + series[i];
  return plot + "\n";
}

void render(const fs::path& figures, const std::string& name, const std::string& size, const std::string& body) {
  fs::create_directories(figures / "data");
  for (const auto& [extension, terminal] :
       {std::pair<std::string, std::string>{"png", "pngcairo size " + size + " font 'Sans,10'"},
        {"svg", "svg size " + size + " dynamic font 'Sans,10'"}}) {
    const fs::path target = figures / (name + "." + extension);
    const fs::path temporary = figures / ("." + name + ".tmp." + extension);
    const fs::path script = figures / "data" / (name + "." + extension + ".gp");
    write_file_atomically(script.string(), "set terminal " + terminal + "\nset output " + quoted(temporary.string()) +
                                               "\n" + body + "\nunset output\n");
    const fs::path log = figures / "data" / (name + ".log");
    const std::string command = "gnuplot " + shell_quoted(script.string()) + " > " + shell_quoted(log.string()) + " 2>&1";
    if (std::system(command.c_str()) != 0) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw InputError("gnuplot failed on " + script.string() + " (see " + log.string() +
                       "; gnuplot-nox is installed by scripts/install-deps.sh)");
    }
    fs::rename(temporary, target);
  }
}

}  // namespace uavbench::report
