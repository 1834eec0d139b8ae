#pragma once
// Where a file came from: the program's version and commit, the command line that made it, and
// when (root attributes of every HDF5 file nlgran writes).
#include <string>

namespace nlgran {

/// The git commit the program was built from (`git describe`, "-dirty" with local changes).
const char* build_commit();
/// Record the command line (main does, once).
void set_command_line(int argc, char** argv);
/// The command line as given (words quoted where they hold spaces); "" if never set.
const std::string& command_line();
/// Now, UTC, ISO 8601 (2026-12-13T23:11:02Z).
std::string utc_now();

}  // namespace nlgran
