#include "rl/learning_curve_figure.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>

#ifndef EXOGUARD_GNUPLOT
#define EXOGUARD_GNUPLOT "gnuplot"
#endif

namespace exoguard::learning {

std::string writeLearningCurveFigure(const std::filesystem::path& csvPath,
                                     const std::filesystem::path& outputStem,
                                     const std::string& title) {
  const std::string gp = outputStem.string() + ".gp";
  const std::string plot = fmt::format(
      "set datafile separator ','\n"
      "set datafile missing 'nan'\n"
      "set key autotitle columnhead\n"
      "set title \"{}\" noenhanced\n"
      "set xlabel 'samples (env steps)'\nset ylabel 'mean return'\n"
      "set y2label 'mean episode length (steps)'\nset y2tics\nset ytics nomirror\n"
      "set grid\nset key bottom right\n"
      "plot '{}' using 2:3 with lines lw 2 title 'mean return', "
      "'' using 2:4 axes x1y2 with lines dt 2 title 'episode length'\n",
      title, csvPath.string());
  std::ofstream out(gp);
  if (!out) return "cannot write '" + gp + "'";
  out << "set terminal pngcairo size 1000,600\nset output '" << outputStem.string() << ".png'\n"
      << plot << "set terminal svg size 1000,600 dynamic\nset output '" << outputStem.string()
      << ".svg'\nreplot\nunset output\n";
  out.close();
  const std::string command = fmt::format("'{}' '{}' 2>'{}.gnuplot.log'", EXOGUARD_GNUPLOT, gp,
                                          outputStem.string());
  const int status = std::system(command.c_str());
  const std::filesystem::path log = outputStem.string() + ".gnuplot.log";
  if (status != 0)
    return fmt::format("gnuplot failed (status {}); see '{}'", status, log.string());
  std::error_code ec;
  if (std::filesystem::file_size(log, ec) == 0 && !ec) std::filesystem::remove(log, ec);
  return {};
}

}  // namespace exoguard::learning
