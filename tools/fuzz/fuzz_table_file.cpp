// libFuzzer target: the table-file reader (read_table_header, load_any_q_table, load_v_table)
// on arbitrary bytes. Only TableFileError / TableTooLarge may come out.
#include <cstdint>
#include <string_view>

#include "learning/table_file.h"
#include "tools/fuzz/fuzz_common.h"

namespace {
constexpr std::uint64_t kMaxBytes = 64ull << 20;  // keep allocations well under the RSS limit
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pitch::learning;
  const auto path = pitch::fuzz::scratch_dir() / "input.qtable";
  pitch::fuzz::put_file(path, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const TableHeader h = read_table_header(path);
    // Load with the header's own dimensions (what `pitch eval` would accept) and with others.
    const auto states = static_cast<std::uint32_t>(h.states);
    const auto actions = static_cast<std::uint32_t>(h.actions);
    if (h.states == states && h.actions == actions && states > 0 && actions > 0) {
      TableInfo info;
      try {
        if (h.kind == TableFileKind::DenseV)
          (void)load_v_table(path, states, &info, kMaxBytes);
        else
          (void)load_any_q_table(path, states, actions, &info, kMaxBytes);
      } catch (const TableFileError&) {
      } catch (const TableTooLarge&) {
      }
    }
    (void)load_any_q_table(path, 3, 2, nullptr, kMaxBytes);
  } catch (const TableFileError&) {
  } catch (const TableTooLarge&) {
  }
  return 0;
}
