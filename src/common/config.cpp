#include "gaitswarm/common/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace gaitswarm {

namespace {
std::string show(const nlohmann::json& j) {
  std::string s = j.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}
template <class T>
std::string range(T lo, T hi) {
  std::ostringstream os;
  os << "[" << lo << ", " << hi << "]";
  return os.str();
}
}  // namespace

ConfigReader::ConfigReader(nlohmann::json object, std::string source, std::string path)
    : object_(std::move(object)), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw ConfigError(source_ + ": " + (path_.empty() ? std::string("top level") : "key \"" + path_ + "\"") +
                      " must be a JSON object, got " + show(object_));
  }
}

ConfigReader ConfigReader::from_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open file");
  std::stringstream buf;
  buf << in.rdbuf();
  return from_string(buf.str(), file.string());
}

ConfigReader ConfigReader::from_string(std::string_view text, std::string source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number that overflows (1e400)
    throw ConfigError(source + ": invalid JSON: " + e.what());
  }
  return ConfigReader(std::move(j), std::move(source));
}

bool ConfigReader::has(std::string_view key) const { return object_.contains(std::string(key)); }

std::string ConfigReader::full_key(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void ConfigReader::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(source_ + ": key \"" + full_key(key) + "\": " + what);
}

const nlohmann::json& ConfigReader::at(std::string_view key) {
  used_.emplace(key);
  return object_.at(std::string(key));
}

void ConfigReader::read(std::string_view key, double& value, double lo, double hi) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_number()) fail(key, "must be a number, got " + show(j));
  double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) fail(key, show(j) + " is out of range " + range(lo, hi));
  value = v;
}

void ConfigReader::read(std::string_view key, std::int64_t& value, std::int64_t lo, std::int64_t hi) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_number_integer()) fail(key, "must be an integer, got " + show(j));
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    fail(key, show(j) + " is out of range " + range(lo, hi));
  std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) fail(key, show(j) + " is out of range " + range(lo, hi));
  value = v;
}

void ConfigReader::read(std::string_view key, int& value, int lo, int hi) {
  std::int64_t v = value;
  read(key, v, static_cast<std::int64_t>(lo), static_cast<std::int64_t>(hi));
  value = static_cast<int>(v);
}

void ConfigReader::read(std::string_view key, std::uint64_t& value) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
    fail(key, "must be a non-negative integer, got " + show(j));
  value = j.get<std::uint64_t>();
}

void ConfigReader::read(std::string_view key, bool& value) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_boolean()) fail(key, "must be true or false, got " + show(j));
  value = j.get<bool>();
}

void ConfigReader::read(std::string_view key, std::string& value) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_string()) fail(key, "must be a string, got " + show(j));
  value = j.get<std::string>();
}

void ConfigReader::read(std::string_view key, std::string& value, const std::vector<std::string>& allowed) {
  if (!has(key)) return;
  std::string v;
  read(key, v);
  for (const auto& a : allowed)
    if (a == v) {
      value = v;
      return;
    }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "\"" + v + "\" is not one of: " + list);
}

void ConfigReader::read(std::string_view key, std::vector<double>& value, double lo, double hi) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_array()) fail(key, "must be an array of numbers, got " + show(j));
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) fail(key, "element " + std::to_string(i) + " must be a number, got " + show(j[i]));
    double v = j[i].get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(key, "element " + std::to_string(i) + " = " + show(j[i]) + " is out of range " + range(lo, hi));
    out.push_back(v);
  }
  value = std::move(out);
}

void ConfigReader::read(std::string_view key, std::vector<int>& value, int lo, int hi) {
  if (!has(key)) return;
  const auto& j = at(key);
  if (!j.is_array()) fail(key, "must be an array of integers, got " + show(j));
  std::vector<int> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number_integer())
      fail(key, "element " + std::to_string(i) + " must be an integer, got " + show(j[i]));
    auto v = j[i].get<std::int64_t>();
    if (v < lo || v > hi)
      fail(key, "element " + std::to_string(i) + " = " + show(j[i]) + " is out of range " + range(lo, hi));
    out.push_back(static_cast<int>(v));
  }
  value = std::move(out);
}

ConfigReader ConfigReader::child(std::string_view key) {
  if (!has(key)) return ConfigReader(nlohmann::json::object(), source_, full_key(key));
  const auto& j = at(key);
  if (!j.is_object()) fail(key, "must be a JSON object, got " + show(j));
  return ConfigReader(j, source_, full_key(key));
}

std::vector<ConfigReader> ConfigReader::children(std::string_view key) {
  std::vector<ConfigReader> out;
  if (!has(key)) return out;
  const auto& j = at(key);
  if (!j.is_array()) fail(key, "must be an array of objects, got " + show(j));
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string p = full_key(key) + "[" + std::to_string(i) + "]";
    if (!j[i].is_object()) throw ConfigError(source_ + ": key \"" + p + "\": must be a JSON object");
    out.emplace_back(j[i], source_, p);
  }
  return out;
}

const nlohmann::json& ConfigReader::raw(std::string_view key) {
  if (!has(key)) fail(key, "is required");
  return at(key);
}

void ConfigReader::finish() const {
  std::string unknown;
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (used_.find(it.key()) == used_.end()) unknown += (unknown.empty() ? "" : ", ") + full_key(it.key());
  }
  if (!unknown.empty()) throw ConfigError(source_ + ": unknown key(s): " + unknown);
}

}  // namespace gaitswarm
