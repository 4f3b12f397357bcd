// Bounded random-input test of the config loaders (CTest label "fuzz"): the shipped configs of
// configs/ are mutated structurally (a value replaced by one of another type or out of range, a
// key deleted, renamed or added) and byte-wise (flips, inserts, deletions, truncation) and fed to
// the train/run, fitness, walk-parameter and compare loaders. Every input must be accepted or
// refused with a ConfigError (exit code 2 and one message in the CLI): any other exception is
// a failure that prints the input. Seeded, fixed iterations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "common/config_fuzz.hpp"

namespace gaitswarm::test {
namespace {

using nlohmann::json;

std::string read_text(const std::string& rel) {
  std::ifstream in(std::string(GAITSWARM_SOURCE_DIR) + "/" + rel);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Seed {
  ConfigKind kind;
  json value;
};

std::vector<Seed> seeds() {
  std::vector<Seed> out;
  auto add = [&](ConfigKind k, const std::string& rel) {
    json j = json::parse(read_text(rel), nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << rel;
    ASSERT_TRUE(load_config_text(k, j.dump())) << rel << " must load as a " << to_string(k) << " config";
    out.push_back({k, std::move(j)});
  };
  for (const char* f : {"configs/bench/rastrigin10.json", "configs/bench/sphere10_clpso.json", "configs/straight.json",
                        "configs/turn.json"})
    add(ConfigKind::train, f);
  for (const char* f : {"configs/fitness/f1.json", "configs/fitness/f2_train.json"}) add(ConfigKind::fitness, f);
  add(ConfigKind::walk, "configs/walk/default.json");
  add(ConfigKind::compare, "configs/compare.json");
  return out;
}

json random_value(std::mt19937_64& rng) {
  switch (rng() % 16) {
    case 0: return nullptr;
    case 1: return true;
    case 2: return -1;
    case 3: return 0;
    case 4: return 1e308;
    case 5: return -1e308;
    case 6: return std::numeric_limits<std::uint64_t>::max();
    case 7: return std::numeric_limits<std::int64_t>::min();
    case 8: return 0.5;
    case 9: return "x";
    case 10: return "";
    case 11: return json::array();
    case 12: return json::object();
    case 13: return json::array({1, "a", nullptr});
    case 14: return 2147483648LL;
    default: return std::string(5000, 'z');
  }
}

/// A random node of `j` (object member or array element), or `j` itself.
json* random_node(json& j, std::mt19937_64& rng) {
  json* node = &j;
  while ((node->is_object() || node->is_array()) && !node->empty() && rng() % 3 != 0) {
    auto it = node->begin();
    std::advance(it, static_cast<long>(rng() % node->size()));
    node = &*it;
  }
  return node;
}

void mutate_structure(json& j, std::mt19937_64& rng) {
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int e = 0; e < edits; ++e) {
    json* n = random_node(j, rng);
    switch (rng() % 5) {
      case 0:
      case 1: *n = random_value(rng); break;
      case 2:  // delete a key
        if (n->is_object() && !n->empty()) {
          auto it = n->begin();
          std::advance(it, static_cast<long>(rng() % n->size()));
          n->erase(it);
        }
        break;
      case 3:  // an unknown key
        if (n->is_object()) (*n)["unknown_" + std::to_string(rng() % 100)] = random_value(rng);
        break;
      default:  // rename a key (a typo)
        if (n->is_object() && !n->empty()) {
          auto it = n->begin();
          std::advance(it, static_cast<long>(rng() % n->size()));
          json v = *it;
          const std::string k = it.key() + "x";
          n->erase(it);
          (*n)[k] = v;
        }
        break;
    }
  }
}

void mutate_bytes(std::string& s, std::mt19937_64& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 4) {
      case 0: s[at] = static_cast<char>(rng()); break;
      case 1: s.insert(at, 1, "{}[]\",:-0e9"[rng() % 11]); break;
      case 2: s.erase(at, 1 + rng() % 8); break;
      default: s.resize(at); break;
    }
  }
}

void expect_config_error_only(ConfigKind kind, const std::string& text, int& accepted, int& refused) {
  try {
    (load_config_text(kind, text) ? accepted : refused) += 1;
  } catch (const std::exception& e) {
    ADD_FAILURE() << to_string(kind) << " loader threw a non-ConfigError (" << e.what() << ") on:\n"
                  << text.substr(0, 2000);
  }
}

TEST(ConfigFuzz, StructuralMutationsAreAcceptedOrRefusedWithConfigError) {
  const auto base = seeds();
  ASSERT_FALSE(base.empty());
  std::mt19937_64 rng(20260101);
  int accepted = 0, refused = 0;
  for (int round = 0; round < 4000 && !HasFailure(); ++round) {
    const Seed& s = base[rng() % base.size()];
    json j = s.value;
    mutate_structure(j, rng);
    expect_config_error_only(s.kind, j.dump(), accepted, refused);
  }
  // The mutations reach both outcomes (the test exercises the checks, not only the parser).
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 1000);
}

TEST(ConfigFuzz, ByteMutationsAreAcceptedOrRefusedWithConfigError) {
  const auto base = seeds();
  ASSERT_FALSE(base.empty());
  std::mt19937_64 rng(4242);
  int accepted = 0, refused = 0;
  for (int round = 0; round < 4000 && !HasFailure(); ++round) {
    const Seed& s = base[rng() % base.size()];
    std::string text = s.value.dump(rng() % 2 ? 2 : -1);
    mutate_bytes(text, rng);
    expect_config_error_only(s.kind, text, accepted, refused);
  }
  EXPECT_GT(refused, 1000);
}

TEST(ConfigFuzz, RandomBytesAreRefused) {
  std::mt19937_64 rng(99);
  int accepted = 0, refused = 0;
  for (int round = 0; round < 2000 && !HasFailure(); ++round) {
    std::string text(rng() % 64, '\0');
    for (auto& c : text) c = static_cast<char>(rng());
    expect_config_error_only(static_cast<ConfigKind>(rng() % static_cast<int>(ConfigKind::count)), text, accepted,
                             refused);
  }
  EXPECT_EQ(accepted, 0);
}

}  // namespace
}  // namespace gaitswarm::test
