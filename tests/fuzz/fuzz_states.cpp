// Fuzz target: the `filter` command's --states CSV reader
// (io::read_filter_states without the file system). A file it accepts gives
// finite numbers only.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "hocbf/io/filter_states.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hocbf;
  constexpr const char* kFile = "states.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_input_errors_only(
      [&] {
        for (const auto& row : io::parse_filter_states(text, kFile)) {
          if (!row.x_hat.allFinite() || !row.u_perf.allFinite()) {
            fuzz::fail("a non-finite number was accepted", text);
          }
        }
      },
      [&](const std::string& message) { fuzz::check_message(message, {kFile}, 1); });
  return 0;
}
