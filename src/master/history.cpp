#include "gaitswarm/master/history.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "gaitswarm/common/run_files.hpp"

namespace gaitswarm::master {

std::size_t write_history_csv(const std::filesystem::path& run_dir, const std::vector<std::string>& names,
                              pso::Sense sense) {
  std::vector<nlohmann::json> rows;
  const std::regex journal_name(R"(evaluations_g[0-9]+\.jsonl)");
  for (const auto& entry : std::filesystem::directory_iterator(run_dir)) {
    if (!std::regex_match(entry.path().filename().string(), journal_name)) continue;
    for (auto& line : gaitswarm::Journal::read(entry.path()))
      if (line.value("evaluated", false)) rows.push_back(std::move(line));
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.at("t").template get<double>() < b.at("t").template get<double>(); });
  std::ostringstream out;
  out << std::setprecision(17) << "time,group,agent,particle,iteration,fitness,cost";
  const std::size_t dim = rows.empty() ? names.size() : rows.front().at("position").size();
  for (std::size_t d = 0; d < dim; ++d) out << ',' << (d < names.size() ? names[d] : std::string("x").append(std::to_string(d)));
  // The backend's metrics (distance_m, fell, ... for gaits), the union over all rows, sorted.
  std::set<std::string> metrics;
  for (const auto& r : rows)
    if (auto it = r.find("metrics"); it != r.end() && it->is_object())
      for (const auto& [k, v] : it->items()) metrics.insert(k);
  metrics.erase("fitness");  // a column already
  for (const auto& m : metrics) out << ',' << m;
  out << '\n';
  for (const auto& r : rows) {
    const double cost = r.at("cost").get<double>();
    out << r.at("t").get<double>() << ',' << r.at("group").get<int>() << ',' << r.at("agent").get<std::string>()
        << ',' << r.at("particle").get<int>() << ',' << r.at("iteration").get<std::uint64_t>() << ','
        << pso::from_cost(sense, cost) << ',' << cost;
    for (double x : r.at("position")) out << ',' << x;
    const auto it = r.find("metrics");
    for (const auto& m : metrics) {
      out << ',';
      if (it != r.end() && it->is_object() && it->contains(m) && it->at(m).is_number()) out << it->at(m).get<double>();
    }
    out << '\n';
  }
  gaitswarm::atomic_write_file(run_dir / "history.csv", out.str());
  return rows.size();
}

}  // namespace gaitswarm::master
