// One fuzz input (tests/fuzz/README.md): a TOML case, optionally followed by a line
// "%%" and one --set override per line. RunCaseInput parses it and, if `model` (the
// fuzzer: one input in 8, by a hash of its bytes, as the model costs 100 times the
// parse), for a valid elastic blade of at most kMaxFuzzElements elements builds its
// structure and modes. It returns normally or throws InputError; anything else is a
// finding.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fem/modes.h"
#include "fem/structure.h"
#include "io/case_reader.h"

namespace rotoraero {

inline constexpr size_t kMaxFuzzElements = 40;

inline void RunCaseInput(std::string_view input, bool model = true) {
  std::string_view text = input;
  std::vector<std::string> overrides;
  const size_t sep = input.find("\n%%\n");
  if (sep != std::string_view::npos) {
    text = input.substr(0, sep);
    std::string_view rest = input.substr(sep + 4);
    while (!rest.empty()) {
      const size_t eol = rest.find('\n');
      overrides.emplace_back(rest.substr(0, eol));
      rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
    }
  }
  Case c = ParseCase(text, "fuzz.toml", overrides);
  if (!model || c.model.type != ModelType::kElasticBlade) return;
  if (c.blade.nodes.size() > kMaxFuzzElements + 1) return;
  Structure s = BuildStructure(c);
  ComputeModes(s.mesh, {.uncoupled = false, .theta = 0.0});
  ComputeModes(s.mesh, {.uncoupled = true, .theta = 0.3});
}

}  // namespace rotoraero
