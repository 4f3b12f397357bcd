#include "gaitswarm/report/run_data.hpp"

#include "gaitswarm/pso/types.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "gaitswarm/report/csv.hpp"

namespace gaitswarm::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open " + file.string());
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// A JSON file the trainer writes atomically: absent is fine (unfinished run), invalid is not.
std::optional<json> read_json_file(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  auto j = json::parse(slurp(file), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(file.string() + " is not a JSON object (damaged or not written by gaitswarm train)");
  return j;
}

std::string plural(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

/// Lines of a JSON-lines journal; the text after the last newline is a torn write.
std::vector<json> read_jsonl(const fs::path& file, std::size_t& bad, bool& torn) {
  std::vector<json> out;
  const std::string text = slurp(file);
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      torn = true;
      break;
    }
    const std::string_view line(text.data() + start, nl - start);
    start = nl + 1;
    if (line.empty()) continue;
    auto j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      ++bad;
      continue;
    }
    out.push_back(std::move(j));
  }
  return out;
}

std::vector<Evaluation> read_journals(const fs::path& dir, bool maximise, std::vector<std::string>& files,
                                      std::size_t& bad, std::size_t& torn) {
  std::vector<Evaluation> out;
  const std::regex name(R"(evaluations_g[0-9]+\.jsonl)");
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), name)) paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    files.push_back(p.filename().string());
    bool t = false;
    for (const auto& j : read_jsonl(p, bad, t)) {
      try {
        if (!j.value("evaluated", false)) continue;  // outside the box: not evaluated (boundary rule)
        Evaluation ev;
        ev.time = j.at("t").get<double>();
        ev.group = j.at("group").get<int>();
        ev.agent = j.value("agent", std::string());
        ev.particle = j.at("particle").get<int>();
        ev.iteration = j.at("iteration").get<std::uint64_t>();
        ev.cost = j.at("cost").get<double>();
        ev.fitness = pso::from_cost(maximise ? pso::Sense::maximise : pso::Sense::minimise, ev.cost);
        ev.params = j.at("position").get<std::vector<double>>();
        out.push_back(std::move(ev));
      } catch (const json::exception&) {
        ++bad;
      }
    }
    if (t) ++torn;
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

/// Parameter names in position order from best.json, whose "parameters" object is keyed by name
/// (sorted by the JSON library) next to the ordered "position": matched by value.
std::vector<std::string> names_from_best(const json& best) {
  std::vector<std::string> names;
  try {
    const auto pos = best.at("position").get<std::vector<double>>();
    const auto& params = best.at("parameters");
    if (!params.is_object() || params.size() != pos.size()) return {};
    for (double x : pos) {
      std::vector<std::string> hits;
      for (const auto& [k, v] : params.items())
        if (v.is_number() && v.get<double>() == x) hits.push_back(k);
      if (hits.size() != 1) return {};
      names.push_back(hits.front());
    }
  } catch (const json::exception&) {
    return {};
  }
  return names;
}

}  // namespace

std::vector<Evaluation> parse_history(const std::string& text, std::vector<std::string>& names,
                                      std::size_t& skipped, bool& torn) {
  const CsvTable csv = parse_csv(text);
  static const std::vector<std::string> kFixed = {"time", "group", "agent", "particle", "iteration", "fitness", "cost"};
  if (csv.header.size() < kFixed.size() || !std::equal(kFixed.begin(), kFixed.end(), csv.header.begin())) {
    std::string got;
    for (std::size_t i = 0; i < std::min<std::size_t>(csv.header.size(), 8); ++i) got += (i ? "," : "") + csv.header[i];
    throw InputError("history.csv: the header must start with time,group,agent,particle,iteration,fitness,cost "
                     "(found \"" + got + "\")");
  }
  names.assign(csv.header.begin() + static_cast<std::ptrdiff_t>(kFixed.size()), csv.header.end());
  skipped = csv.skipped_rows;
  torn = csv.torn_last_line;
  std::vector<Evaluation> out;
  out.reserve(csv.rows.size());
  for (const auto& r : csv.rows) {
    std::vector<double> v(r.size());
    bool ok = true;
    for (std::size_t i = 0; i < r.size() && ok; ++i) {
      if (i == 2) continue;  // agent address
      const auto x = parse_number(r[i]);
      // group, particle, iteration: non-negative integers; time, fitness, cost: finite.
      const bool integral = i == 1 || i == 3 || i == 4;
      ok = x && std::isfinite(*x) && (!integral || (*x >= 0 && *x <= 1e15 && *x == std::floor(*x)));
      if (ok) v[i] = *x;
    }
    if (!ok) {
      ++skipped;
      continue;
    }
    Evaluation ev;
    ev.time = v[0];
    ev.group = static_cast<int>(v[1]);
    ev.agent = r[2];
    ev.particle = static_cast<int>(v[3]);
    ev.iteration = static_cast<std::uint64_t>(v[4]);
    ev.fitness = v[5];
    ev.cost = v[6];
    ev.params.assign(v.begin() + static_cast<std::ptrdiff_t>(kFixed.size()), v.end());
    out.push_back(std::move(ev));
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

std::optional<std::size_t> RunData::best_index() const {
  if (evaluations.empty()) return std::nullopt;
  std::size_t b = 0;
  for (std::size_t i = 1; i < evaluations.size(); ++i)
    if (evaluations[i].cost < evaluations[b].cost) b = i;
  return b;
}

std::optional<double> RunData::wall_time_s() const {
  for (const auto* j : {&best, &progress})
    if (*j && (*j)->contains("elapsed_s") && (*j)->at("elapsed_s").is_number()) return (*j)->at("elapsed_s").get<double>();
  if (evaluations.size() >= 2) return evaluations.back().time - evaluations.front().time;
  return std::nullopt;
}

RunData load_run(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + " is not a directory");
  RunData run;
  run.dir = dir;
  bool journals = false;
  for (const auto& e : fs::directory_iterator(dir))
    journals = journals || std::regex_match(e.path().filename().string(), std::regex(R"(evaluations_g[0-9]+\.jsonl)"));
  const bool any = journals || fs::exists(dir / "history.csv") || fs::exists(dir / "best.json") ||
                   fs::exists(dir / "progress.json") || fs::exists(dir / "config.json") ||
                   fs::exists(dir / "exchanges.jsonl");
  if (!any)
    throw InputError(dir.string() + " is not a gaitswarm run directory (none of config.json, best.json, "
                     "progress.json, history.csv, evaluations_g*.jsonl, exchanges.jsonl)");
  run.config = read_json_file(dir / "config.json");
  run.best = read_json_file(dir / "best.json");
  run.progress = read_json_file(dir / "progress.json");
  if (!run.config) run.notes.push_back("config.json is missing.");
  if (!run.best)
    run.notes.push_back("best.json is missing: no exchange has completed yet (or the run stopped before one); "
                        "the best values shown are taken from the evaluations.");
  const auto objective = [&]() -> std::string {
    for (const auto* j : {&run.config, &run.best}) {
      if (!*j) continue;
      const auto& o = (*j)->contains("objective") ? (*j)->at("objective") : json();
      if (o.is_string()) return o.get<std::string>();
      if (o.is_object() && o.contains("function") && o.at("function").is_string()) return o.at("function").get<std::string>();
    }
    return {};
  }();
  run.maximise = objective == "gait";

  // Evaluations: history.csv (merged when the run ends), else the journals of a running or
  // killed run; the source with more evaluations wins (history.csv of an earlier stage of a
  // resumed run is older than the journals).
  std::vector<std::string> names;
  if (fs::exists(dir / "history.csv")) {
    std::size_t skipped = 0;
    bool torn = false;
    run.evaluations = parse_history(slurp(dir / "history.csv"), names, skipped, torn);
    run.evaluations_source = "history.csv";
    if (torn) run.notes.push_back("history.csv: the last line has no line end (torn write); it was ignored.");
    if (skipped) run.notes.push_back("history.csv: " + plural(skipped, "malformed row") + " skipped.");
  }
  if (journals) {
    std::vector<std::string> files;
    std::size_t bad = 0, torn = 0;
    auto from_journals = read_journals(dir, run.maximise, files, bad, torn);
    const bool use = from_journals.size() > run.evaluations.size();
    if (use) {
      if (!run.evaluations_source.empty())
        run.notes.push_back("history.csv has " + std::to_string(run.evaluations.size()) + " rows but the journals " +
                            std::to_string(from_journals.size()) + " evaluations (resumed run?): the journals are used.");
      run.evaluations = std::move(from_journals);
      run.evaluations_source.clear();
      for (const auto& f : files) run.evaluations_source += (run.evaluations_source.empty() ? "" : ", ") + f;
      if (torn) run.notes.push_back("evaluation journals: " + plural(torn, "torn last line") + " ignored.");
      if (bad) run.notes.push_back("evaluation journals: " + plural(bad, "malformed line") + " skipped.");
    }
  }
  if (run.evaluations_source.empty()) {
    run.notes.push_back("No evaluations found (neither history.csv nor evaluations_g*.jsonl).");
  } else if (run.evaluations_source != "history.csv") {
    run.notes.push_back("history.csv is missing (it is written when the run ends): evaluations read from the journals.");
  }
  if (names.empty() && run.best) names = names_from_best(*run.best);
  const std::size_t dim = run.evaluations.empty() ? names.size() : run.evaluations.front().params.size();
  const auto before = run.evaluations.size();
  std::erase_if(run.evaluations, [dim](const Evaluation& e) { return e.params.size() != dim; });
  if (run.evaluations.size() != before)
    run.notes.push_back(plural(before - run.evaluations.size(), "evaluation") + " with a different parameter count skipped.");
  if (names.size() != dim) {
    names.clear();
    for (std::size_t d = 0; d < dim; ++d) names.push_back("x" + std::to_string(d));
  }
  run.param_names = std::move(names);

  if (fs::exists(dir / "exchanges.jsonl")) {
    std::size_t bad = 0;
    bool torn = false;
    const auto lines = read_jsonl(dir / "exchanges.jsonl", bad, torn);
    run.exchanges = lines.size();
    if (!lines.empty() && lines.back().contains("gbest_cost") && lines.back().at("gbest_cost").is_number())
      run.last_gbest_cost = lines.back().at("gbest_cost").get<double>();
    if (torn) run.notes.push_back("exchanges.jsonl: the last line is torn; it was ignored.");
    if (bad) run.notes.push_back("exchanges.jsonl: " + plural(bad, "malformed line") + " skipped.");
  }
  if (fs::is_directory(dir / "logs")) {
    for (const auto& e : fs::directory_iterator(dir / "logs"))
      if (e.is_regular_file()) run.logs.push_back({e.path().filename().string(), e.file_size()});
    std::sort(run.logs.begin(), run.logs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  }
  if (fs::exists(dir / "walk_telemetry.csv")) {
    run.telemetry = read_telemetry(dir / "walk_telemetry.csv");
    if (run.telemetry->torn_last_line) run.notes.push_back("walk_telemetry.csv: the torn last line was ignored.");
    if (run.telemetry->skipped_rows)
      run.notes.push_back("walk_telemetry.csv: " + plural(run.telemetry->skipped_rows, "malformed row") + " skipped.");
  }
  return run;
}

}  // namespace gaitswarm::report
