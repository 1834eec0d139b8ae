#include "core/provenance.h"

#include <ctime>

#include "nlgran_commit.h"

namespace nlgran {

namespace {
std::string& stored_command() {
  static std::string s;
  return s;
}
}  // namespace

const char* build_commit() { return NLGRAN_COMMIT; }

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) {
    const std::string w = argv[k];
    s += (k ? " " : "") + (w.find_first_of(" \t'\"") == std::string::npos ? w : "'" + w + "'");
  }
  stored_command() = s;
}

const std::string& command_line() { return stored_command(); }

std::string utc_now() {
  char text[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace nlgran
