// libFuzzer target: the config loaders (train/run, fitness, walk parameters, compare). The first
// byte picks the loader, the rest is the file's text. Only ConfigError may escape a loader.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "common/config_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using gaitswarm::test::ConfigKind;
  const auto kind = static_cast<ConfigKind>(data[0] % static_cast<std::uint8_t>(ConfigKind::count));
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    gaitswarm::test::load_config_text(kind, text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s loader: escaped exception that is not a ConfigError: %s\n", to_string(kind), e.what());
    std::abort();
  }
  return 0;
}
