// libFuzzer target: the world-file loader with --set overrides. The input is YAML text,
// optionally followed by a line "#--set" and then one override ("a.b=value") per line.
// Only ConfigError may come out (a clean, located error); anything else is a finding.
#include <cstdint>
#include <string>

#include "tools/fuzz/fuzz_common.h"
#include "worlds/config_error.h"
#include "worlds/world_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto parts = pitch::fuzz::split_at(input, "\n#--set\n");
  std::vector<std::string> overrides;
  if (parts.size() > 1) {
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const auto lines = pitch::fuzz::split_at(parts[i], "\n");
      for (const auto& l : lines)
        if (!l.empty()) overrides.push_back(l);
    }
  }
  try {
    const pitch::worlds::World w = pitch::worlds::load_world_text(parts[0], "fuzz.yaml", overrides);
    (void)pitch::worlds::describe(w);
  } catch (const pitch::worlds::ConfigError&) {
  }
  return 0;
}
