#include "gaitswarm/report/report.hpp"

#include <algorithm>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unistd.h>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/report/csv.hpp"
#include "gaitswarm/report/html.hpp"

namespace gaitswarm::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kTopRows = 20;

constexpr const char* kHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>gaitswarm report</title>
<style>
body{font-family:sans-serif;margin:1.5em auto;max-width:1200px;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;font-size:.9em}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left}
th{background:#f3f3f3}td.n{text-align:right;font-variant-numeric:tabular-nums}
.notes{background:#fff7e0;border:1px solid #e0c060;padding:.5em 1em .5em 2em}
.grid{display:flex;flex-wrap:wrap;gap:.5em}figure{margin:0 0 1em 0}figcaption{font-size:.85em;color:#555}
img{max-width:100%;border:1px solid #eee}pre{background:#f6f6f6;padding:.5em;overflow:auto;font-size:.85em}
.params{font-size:.8em;color:#444}
</style>
<script>
// Records whether every plot loaded (used by the test that renders the page headless).
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.body.setAttribute('data-images-total', String(imgs.length));
  document.body.setAttribute('data-images-loaded', String(ok));
});
</script>
</head>
)";

/// `key` of a JSON object as display text (strings as they are, other values as JSON).
std::optional<std::string> field(const std::optional<json>& j, const char* key) {
  if (!j || !j->contains(key) || j->at(key).is_null()) return std::nullopt;
  const auto& v = j->at(key);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return format_number(v.get<double>());
  return v.dump();
}

std::string first_of(std::initializer_list<std::optional<std::string>> values, const std::string& fallback = "unknown") {
  for (const auto& v : values)
    if (v) return *v;
  return fallback;
}

class Page {
 public:
  Page& raw(std::string_view s) {
    out_ << s;
    return *this;
  }
  Page& text(std::string_view s) {
    out_ << escape(s);
    return *this;
  }
  void row(std::string_view key, const std::string& value, std::string_view id = {}) {
    out_ << "<tr><th>" << escape(key) << "</th><td";
    if (!id.empty()) out_ << " id=\"" << id << "\"";
    out_ << ">" << escape(value) << "</td></tr>\n";
  }
  void figures(const std::vector<Figure>& figs, const std::string& img_dir, bool grid) {
    if (grid) out_ << "<div class=\"grid\">\n";
    for (const auto& f : figs)
      out_ << "<figure><img src=\"" << escape(url_segment(img_dir)) << '/' << escape(url_segment(f.file))
           << "\" alt=\"" << escape(f.caption) << "\" data-points=\"" << f.points << "\"><figcaption>"
           << escape(f.caption) << "</figcaption></figure>\n";
    if (grid) out_ << "</div>\n";
  }
  [[nodiscard]] std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

std::string params_text(const std::vector<std::string>& names, const std::vector<double>& x) {
  std::string s;
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (d) s += ", ";
    if (d < names.size()) {
      s += names[d];
    } else {
      s += 'x';
      s += std::to_string(d);
    }
    s += '=';
    s += format_number(x[d]);
  }
  return s;
}

void summary(Page& p, const RunData& run) {
  const auto& cfg = run.config;
  const auto objective = [&]() -> std::string {
    if (cfg && cfg->contains("objective") && cfg->at("objective").is_object()) {
      const auto& o = cfg->at("objective");
      std::string s = o.value("function", std::string("?"));
      if (o.contains("dimension")) s += ", dimension " + o.at("dimension").dump();
      return s;
    }
    return first_of({field(run.best, "objective")});
  }();
  const auto best = run.best_index();
  p.raw("<h2 id=\"summary\">Summary</h2>\n<table id=\"summary-table\" data-evaluations=\"")
      .raw(std::to_string(run.evaluations.size()))
      .raw("\">\n");
  p.row("Run directory", run.dir.string());
  p.row("Run id", first_of({field(run.best, "run_id"), field(run.progress, "run_id")}));
  p.row("Algorithm", first_of({field(run.best, "algorithm"), field(cfg, "algorithm")}));
  p.row("Objective", objective);
  p.row("Evaluations", std::to_string(run.evaluations.size()), "summary-evaluations");
  p.row("Evaluations counted by the master", first_of({field(run.best, "evaluations"), field(run.progress, "evaluations")}, "not recorded yet"));
  p.row("Evaluation budget", first_of({field(run.progress, "max_evaluations"), field(cfg, "max_evaluations")}));
  p.row("Best fitness (evaluations)", best ? format_number(run.evaluations[*best].fitness) : "none", "summary-best-fitness");
  p.row("Best fitness (best.json)", first_of({field(run.best, "fitness")}, "no best.json"));
  const auto wall = run.wall_time_s();
  p.row("Wall time", wall ? format_duration(*wall) : "unknown");
  p.row("Exchanges (exchanges.jsonl)", std::to_string(run.exchanges));
  const auto finished = field(run.progress, "finished");
  p.row("Finished", finished ? (*finished == "true" ? "yes" : "no (still running, or stopped before the end)") : "unknown (no progress.json)");
  p.row("Stop reason", first_of({field(run.best, "stop_reason"), field(run.progress, "stop_reason")}, "none recorded"));
  p.row("Seed", first_of({field(cfg, "seed")}));
  if (cfg && cfg->contains("swarm") && cfg->at("swarm").is_object()) {
    const auto& s = cfg->at("swarm");
    p.row("Groups x agents", (s.contains("groups") ? s.at("groups").dump() : "?") + " x " +
                                 (s.contains("agents_per_group") ? s.at("agents_per_group").dump() : "?"));
  }
  p.row("Date", first_of({field(run.best, "date")}, "not recorded yet"));
  p.row("Evaluations read from", run.evaluations_source.empty() ? "nothing" : run.evaluations_source);
  p.raw("</table>\n");
}

void top_table(Page& p, const RunData& run) {
  const auto& ev = run.evaluations;
  std::vector<std::size_t> order(ev.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t k = std::min(kTopRows, ev.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](std::size_t a, std::size_t b) { return ev[a].cost < ev[b].cost || (ev[a].cost == ev[b].cost && a < b); });
  p.raw("<h2 id=\"top\">Top ").raw(std::to_string(k)).raw(" evaluations</h2>\n");
  if (k == 0) {
    p.raw("<p>No evaluations yet.</p>\n");
    return;
  }
  p.raw("<table id=\"top-evaluations\">\n<tr><th>rank</th><th>evaluation</th><th>time [s]</th><th>group</th>"
        "<th>particle</th><th>iteration</th><th>agent</th><th>fitness</th><th>parameters</th></tr>\n");
  for (std::size_t r = 0; r < k; ++r) {
    const auto& e = ev[order[r]];
    p.raw("<tr><td class=\"n\">").raw(std::to_string(r + 1)).raw("</td><td class=\"n\">")
        .raw(std::to_string(order[r] + 1)).raw("</td><td class=\"n\">").text(format_number(e.time - ev.front().time))
        .raw("</td><td class=\"n\">").raw(std::to_string(e.group)).raw("</td><td class=\"n\">")
        .raw(std::to_string(e.particle)).raw("</td><td class=\"n\">").raw(std::to_string(e.iteration))
        .raw("</td><td>").text(e.agent).raw("</td><td class=\"n\">").text(format_number(e.fitness))
        .raw("</td><td class=\"params\">").text(params_text(run.param_names, e.params)).raw("</td></tr>\n");
  }
  p.raw("</table>\n");
}

}  // namespace

std::string render_page(const RunData& run, const PlotSet& plots, const std::string& img_dir) {
  Page p;
  p.raw(kHead).raw("<body>\n<h1>gaitswarm run report: ").text(run.dir.filename().empty() ? run.dir.string() : run.dir.filename().string()).raw("</h1>\n");
  std::vector<std::string> notes = run.notes;
  notes.insert(notes.end(), plots.notes.begin(), plots.notes.end());
  if (!notes.empty()) {
    p.raw("<ul class=\"notes\" id=\"notes\">\n");
    for (const auto& n : notes) p.raw("<li>").text(n).raw("</li>\n");
    p.raw("</ul>\n");
  }
  summary(p, run);
  p.raw("<h2 id=\"fitness\">Fitness</h2>\n");
  if (plots.fitness.empty()) p.raw("<p>No evaluations to plot.</p>\n");
  p.figures(plots.fitness, img_dir, false);
  p.raw("<h2 id=\"parameters\">Parameters of the best so far</h2>\n");
  if (const auto b = run.best_index()) {
    p.raw("<p>Best evaluation (number ").raw(std::to_string(*b + 1)).raw("): ")
        .text(params_text(run.param_names, run.evaluations[*b].params)).raw("</p>\n");
  }
  p.figures(plots.parameters, img_dir, true);
  top_table(p, run);
  p.raw("<h2 id=\"gait\">Best gait</h2>\n");
  if (!run.telemetry) {
    p.raw("<p id=\"gait-missing\">No walk telemetry: this run directory has no walk_telemetry.csv, so there are no "
          "COM/ZMP, swing foot or walked path plots (the file format is in docs/report.md).</p>\n");
  } else {
    p.raw("<p>From walk_telemetry.csv, ").raw(std::to_string(run.telemetry->rows)).raw(" rows.</p>\n");
    p.figures(plots.gait, img_dir, false);
  }
  p.raw("<h2 id=\"files\">Logs</h2>\n");
  if (run.logs.empty()) p.raw("<p>No logs/ folder.</p>\n");
  p.raw("<ul>\n");
  for (const auto& l : run.logs) p.raw("<li>logs/").text(l.name).raw(" (").raw(std::to_string(l.bytes)).raw(" bytes)</li>\n");
  p.raw("</ul>\n");
  if (run.config) p.raw("<details><summary>config.json</summary><pre>").text(run.config->dump(2)).raw("</pre></details>\n");
  p.raw("</body></html>\n");
  return p.str();
}

ReportResult write_report(const ReportOptions& options) {
  const RunData run = load_run(options.run_dir);
  ReportResult res;
  res.html = options.out.empty() ? options.run_dir / "report.html" : options.out;
  if (fs::is_directory(res.html) || res.html.stem().empty())
    throw InputError("--out " + res.html.string() + ": must name an HTML file, e.g. report.html");
  const fs::path parent = res.html.parent_path().empty() ? fs::path(".") : res.html.parent_path();
  fs::create_directories(parent);
  const std::string img_dir = res.html.stem().string();
  res.image_dir = parent / img_dir;
  if (fs::exists(res.image_dir) && !fs::is_directory(res.image_dir))
    throw InputError(res.image_dir.string() + " exists and is not a directory (the report puts its images there)");
  const PlotSet plots = make_plots(run, res.image_dir, options.gnuplot);
  const fs::path tmp = res.html.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << render_page(run, plots, img_dir);
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, res.html);
  res.evaluations = run.evaluations.size();
  res.images = plots.fitness.size() + plots.parameters.size() + plots.gait.size();
  res.notes = run.notes;
  res.notes.insert(res.notes.end(), plots.notes.begin(), plots.notes.end());
  logger("report")->info("{}: evaluations {}, plots {} in {}", res.html.string(), res.evaluations, res.images,
                         res.image_dir.string());
  return res;
}

}  // namespace gaitswarm::report
