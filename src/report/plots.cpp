#include "gaitswarm/report/plots.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gaitswarm::report {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "?";  // gnuplot: `set datafile missing '?'`
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + file.string());
}

std::string tail_of(const fs::path& file, std::size_t max_chars) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  return t.size() > max_chars ? "..." + t.substr(t.size() - max_chars) : t;
}

/// One panel of a figure: curves "using" columns of a data file.
struct Curve {
  std::string file, x, y, style, title;
};

std::string plot_command(const std::vector<Curve>& curves) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    s += (i ? ", \\\n     " : "") + gnuplot_quote(c.file) + " using " + c.x + ":" + c.y + " " + c.style +
         (c.title.empty() ? " notitle" : " title " + gnuplot_quote(c.title));
  }
  return s + "\n";
}

constexpr const char* kPreamble =
    "set datafile missing '?'\n"
    "set autoscale xfix\n"
    "set grid lc rgb '#dddddd'\n"
    "set key top right opaque box\n"
    "set style line 1 lc rgb '#1f77b4' lw 2\n";

/// Walk-telemetry figures: panels of curves from tel.dat (column c+1 = kTelemetryColumns[c]).
void gait_figures(const Telemetry& tel, const fs::path& dir, std::ostringstream& gp, PlotSet& set) {
  std::ostringstream data;
  data << "#";
  for (const auto c : kTelemetryColumns) data << ' ' << c;
  data << '\n';
  for (std::size_t r = 0; r < tel.rows; ++r) {
    for (std::size_t c = 0; c < kTelemetryColumns.size(); ++c) data << (c ? " " : "") << num(tel.values[c][r]);
    data << '\n';
  }
  write_text(dir / "tel.dat", data.str());
  const auto col = [](std::string_view n) { return std::to_string(Telemetry::index(n) + 1); };
  const auto curves = [&](std::string_view x, std::vector<std::pair<std::string_view, std::string>> ys,
                          const std::string& style) {
    std::vector<Curve> out;
    for (const auto& [y, title] : ys)
      if (tel.has(x) && tel.has(y)) out.push_back({"tel.dat", col(x), col(y), style, title});
    return out;
  };
  struct Panel {
    std::string xlabel, ylabel;
    std::vector<Curve> curves;
    bool equal_axes = false;
  };
  const auto figure = [&](const std::string& file, const std::string& caption, std::vector<Panel> panels) {
    std::erase_if(panels, [](const Panel& p) { return p.curves.empty(); });
    if (panels.empty() || tel.rows == 0) {
      set.notes.push_back(caption + ": not plotted (walk_telemetry.csv has no rows or lacks its columns).");
      return;
    }
    gp << "set terminal pngcairo size 900," << 300 * panels.size() << " noenhanced font 'sans,10'\n"
       << "set output " << gnuplot_quote(file) << "\nset multiplot layout " << panels.size() << ",1\n";
    for (const auto& p : panels)
      gp << "set xlabel " << gnuplot_quote(p.xlabel) << "\nset ylabel " << gnuplot_quote(p.ylabel) << "\n"
         << (p.equal_axes ? "set size ratio -1\n" : "set size noratio\n") << plot_command(p.curves);
    gp << "unset multiplot\nset size noratio\nset output\n";
    set.gait.push_back({file, caption, tel.rows});
  };
  const std::string line = "with lines lw 2", dash = "with lines dt 2 lw 2", thin = "with lines lw 1";
  figure("gait_com_zmp.png", "Centre of mass (planned and measured) and ZMP against time",
         {{"t [s]", "x [m]",
           [&] {
             auto c = curves("t", {{"com_plan_x", "COM planned"}}, dash);
             auto m = curves("t", {{"com_x", "COM measured"}, {"zmp_x", "ZMP"}}, line);
             c.insert(c.end(), m.begin(), m.end());
             return c;
           }()},
          {"t [s]", "y [m]", [&] {
             auto c = curves("t", {{"com_plan_y", "COM planned"}}, dash);
             auto m = curves("t", {{"com_y", "COM measured"}, {"zmp_y", "ZMP"}}, thin);
             c.insert(c.end(), m.begin(), m.end());
             return c;
           }()}});
  figure("gait_swing.png", "Swing foot: height and forward position against time, and height over forward position",
         {{"t [s]", "swing foot z [m]", curves("t", {{"swing_z", "swing z"}}, line)},
          {"t [s]", "swing foot x [m]", curves("t", {{"swing_x", "swing x"}}, line)},
          {"swing foot x [m]", "swing foot z [m]", curves("swing_x", {{"swing_z", "swing foot path"}}, thin)}});
  auto path = curves("torso_x", {{"torso_y", "torso"}}, line);
  const auto com = curves("com_x", {{"com_y", "COM measured"}}, thin);
  path.insert(path.end(), com.begin(), com.end());
  // Equal axes show turns as they are; a nearly straight walk would be a flat strip, so it gets
  // free axes (and says so).
  const auto span = [&](std::string_view c) {
    double lo = 0, hi = 0;
    bool first = true;
    if (tel.has(c))
      for (double v : tel.col(c))
        if (std::isfinite(v)) {
          lo = first ? v : std::min(lo, v);
          hi = first ? v : std::max(hi, v);
          first = false;
        }
    return hi - lo;
  };
  const double sx = std::max(span("torso_x"), span("com_x")), sy = std::max(span("torso_y"), span("com_y"));
  const bool equal = std::min(sx, sy) >= 0.2 * std::max(sx, sy);
  figure("gait_path.png",
         std::string("Walked path seen from above (torso and COM, ") + (equal ? "equal axes)" : "y axis stretched)"),
         {{"x [m]", "y [m]", path, equal}});
}

}  // namespace

void run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& script) {
  const fs::path log = dir / "gnuplot.log";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    if (std::freopen("gnuplot.log", "w", stdout) == nullptr || ::dup2(1, 2) < 0) ::_exit(126);
    ::execlp(gnuplot.c_str(), gnuplot.c_str(), script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw std::runtime_error("cannot run \"" + gnuplot + "\": is gnuplot installed (Debian package gnuplot-nox)?");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed (" + log.string() + "):\n" + tail_of(log, 2000));
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

PlotSet make_plots(const RunData& run, const fs::path& dir, const std::string& gnuplot) {
  fs::create_directories(dir);
  PlotSet set;
  std::ostringstream gp;
  gp << kPreamble;
  const auto& ev = run.evaluations;
  const std::size_t n = ev.size();
  const std::size_t dim = run.param_names.size();
  const std::string fit_label = std::string("fitness (") + (run.maximise ? "maximised" : "minimised") + ")";

  if (n > 0) {
    // evals.dat: index, fitness, group, best-so-far fitness, parameters.
    // best.dat: the best-so-far evaluation at each improvement, and once more at the end.
    std::ostringstream evals, best;
    std::map<int, std::vector<std::pair<std::size_t, double>>> group_best;  // group -> improvements
    std::map<int, double> group_cost;
    std::size_t b = 0;
    double fmin = ev.front().fitness, fmax = fmin;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& e = ev[i];
      fmin = std::min(fmin, e.fitness);
      fmax = std::max(fmax, e.fitness);
      const bool improved = i == 0 || e.cost < ev[b].cost;
      if (improved) b = i;
      evals << i + 1 << ' ' << num(e.fitness) << ' ' << e.group << ' ' << num(ev[b].fitness);
      for (double x : e.params) evals << ' ' << num(x);
      evals << '\n';
      if (improved || i + 1 == n) {
        best << i + 1 << ' ' << num(ev[b].fitness);
        for (double x : ev[b].params) best << ' ' << num(x);
        best << '\n';
      }
      auto gc = group_cost.find(e.group);
      if (gc == group_cost.end() || e.cost < gc->second) {
        group_cost[e.group] = e.cost;
        group_best[e.group].emplace_back(i + 1, e.fitness);
      }
    }
    write_text(dir / "evals.dat", evals.str());
    write_text(dir / "best.dat", best.str());
    std::ostringstream groups;
    std::vector<Curve> group_curves;
    std::size_t block = 0;
    for (auto& [g, pts] : group_best) {
      pts.emplace_back(n, pts.back().second);  // extend the step line to the last evaluation
      for (const auto& [i, f] : pts) groups << i << ' ' << num(f) << '\n';
      groups << "\n\n";
      group_curves.push_back({"groups.dat", "1", "2", "index " + std::to_string(block++) + " with steps lw 2",
                              "group " + std::to_string(g)});
    }
    write_text(dir / "groups.dat", groups.str());
    // Log scale for positive minimised costs spanning decades (benchmark functions).
    const bool logy = !run.maximise && fmin > 0 && fmax / fmin > 50;
    gp << (logy ? "set logscale y\n" : "unset logscale y\n")
       << "set terminal pngcairo size 900,420 noenhanced font 'sans,10'\nset output 'fitness.png'\n"
       << "set xlabel 'evaluations'\nset ylabel " << gnuplot_quote(fit_label) << "\n"
       << plot_command({{"evals.dat", "1", "2", "with points pt 7 ps 0.3 lc rgb '#a0a0a0'", "evaluations"},
                        {"evals.dat", "1", "4", "with steps ls 1", "best so far"}})
       << "set output\n";
    set.fitness.push_back({"fitness.png", "Best-so-far " + fit_label + " over evaluations; grey: every evaluation", n});
    gp << "set output 'fitness_groups.png'\n" << (group_curves.size() > 12 ? "unset key\n" : "")
       << plot_command(group_curves) << "set output\nset key top right opaque box\nunset logscale y\n";
    set.fitness.push_back({"fitness_groups.png", "Best-so-far " + fit_label + " of each group over evaluations (all groups)", n});

    gp << "set terminal pngcairo size 420,260 noenhanced font 'sans,9'\nunset key\nset xlabel 'evaluations'\n";
    for (std::size_t d = 0; d < dim; ++d) {
      char file[32];
      std::snprintf(file, sizeof file, "param_%03zu.png", d);
      const std::string c = std::to_string(d + 5);  // evals.dat: index, fitness, group, best, parameters
      gp << "set output '" << file << "'\nunset ylabel\n"
         << "set title " << gnuplot_quote(run.param_names[d]) << "\n"
         << plot_command({{"evals.dat", "1", c, "with dots lc rgb '#b0b0b0'", ""},
                          {"best.dat", "1", std::to_string(d + 3), "with steps ls 1", ""}})
         << "set output\n";
      set.parameters.push_back({file, run.param_names[d] + ": best-so-far value (line), every evaluation (grey)", n});
    }
    gp << "unset title\nset key top right opaque box\n";
  } else {
    set.notes.push_back("No evaluations: the fitness and parameter plots are left out.");
  }
  if (run.telemetry) gait_figures(*run.telemetry, dir, gp, set);

  const bool any = !set.fitness.empty() || !set.gait.empty();
  write_text(dir / "plot.gp", gp.str());
  if (!any) return set;
  run_gnuplot(gnuplot, dir);
  for (const auto* figs : {&set.fitness, &set.parameters, &set.gait})
    for (const auto& f : *figs)
      if (!fs::exists(dir / f.file) || fs::file_size(dir / f.file) == 0)
        throw std::runtime_error("gnuplot wrote no " + (dir / f.file).string() + " (see " + (dir / "gnuplot.log").string() + ")");
  return set;
}

}  // namespace gaitswarm::report
