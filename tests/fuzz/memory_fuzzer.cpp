// libFuzzer target: the memory loaders (io::parse_memory, and io::parse_model for every other model). Bad
// input must be refused with groundhog::InputError; anything else is a bug that libFuzzer reports.
#include <cstddef>
#include <cstdint>
#include <string>

#include <groundhog/core/input_error.h>

#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    groundhog::fuzz::memory_entry(bytes);
  } catch (const groundhog::InputError&) {
    // Refused with a message: what bad input must get.
  }
  return 0;
}
