#pragma once
// The small bench programs' command lines (bench_core_latency, bench_team_sync): "--name value"
// pairs; a bad one gets one line naming it and exit 2.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace nlgran::bench {

[[noreturn]] inline void bad(const char* program, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", program, what.c_str());
  std::exit(2);
}

/// `text` as an integer in [lo, hi], for `option`.
inline long number(const char* program, const char* text, const char* option, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi)
    bad(program, std::string(option) + ": '" + text + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

/// An integer option and the range it allows.
struct IntegerOption {
  std::string name;
  long* value;
  long lo, hi;
};

/// Every "--name value" of argv into `integers`, or else to `other(name, value)`, which returns
/// false for an unknown name. `usage` lists the options for the error lines.
inline void parse_options(const char* program, int argc, char** argv, const std::vector<IntegerOption>& integers,
                          const std::string& usage,
                          const std::function<bool(const std::string&, const char*)>& other = {}) {
  for (int k = 1; k < argc; k += 2) {
    const std::string arg = argv[k];
    if (k + 1 >= argc) bad(program, arg + ": needs a value (options: " + usage + ")");
    bool known = false;
    for (const IntegerOption& o : integers)
      if (arg == o.name) *o.value = number(program, argv[k + 1], o.name.c_str(), o.lo, o.hi), known = true;
    if (!known && !(other && other(arg, argv[k + 1]))) bad(program, "unknown option " + arg + " (options: " + usage + ")");
  }
}

}  // namespace nlgran::bench
