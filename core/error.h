#pragma once
// Errors a user can act on. Everything below apps/ throws these; apps/ turns them into one line
// on stderr and a non-zero exit code. Nothing below apps/ calls exit().
#include <stdexcept>
#include <string>

namespace nlgran {

/// Bad input: a scene, a run file or a command-line value. The message names the file, the key,
/// the line where known and the allowed range, and is printed as it is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A simulation that cannot go on (NaN, a grain lost, overlaps too large). The message names
/// the step, the grain and what happened.
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& message) : std::runtime_error(message) {}
};

/// A run stopped on request (SIGINT/SIGTERM) after writing its checkpoint. Not a failure of the
/// input or the physics: the run can be resumed.
class RunStopped : public std::runtime_error {
 public:
  explicit RunStopped(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace nlgran
