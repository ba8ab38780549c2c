// libFuzzer target: the --set overrides (scenario::parse_override, then parse_scenario), one a line. Bad
// input must be refused with groundhog::InputError; anything else is a bug that libFuzzer reports.
#include <cstddef>
#include <cstdint>
#include <string>

#include <groundhog/core/input_error.h>

#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    groundhog::fuzz::override_entry(bytes, GROUNDHOG_FUZZ_ANCHOR);
  } catch (const groundhog::InputError&) {
    // Refused with a message: what bad input must get.
  }
  return 0;
}
