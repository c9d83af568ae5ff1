// libFuzzer target for the case reader and the override parser (io/case_reader.h),
// and the finite-element model a valid case builds (fem/); the input format is in
// case_input.h. Every input must end in a Case or an InputError: any other exception
// escapes and aborts (a finding), as does an assertion, a sanitizer report or a
// timeout. Build and run: scripts/fuzz.sh (CI: .ci/run).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>

#include "core/error.h"
#include "fuzz/case_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const bool model = std::hash<std::string_view>()(input) % 8 == 0;
  try {
    rotoraero::RunCaseInput(input, model);
  } catch (const rotoraero::InputError&) {
    // The contract: bad input is an InputError.
  }
  return 0;
}
