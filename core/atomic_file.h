#pragma once
// Outputs appear whole or not at all: write to a temporary name beside the target, then rename
// (atomic on one file system). On any failure the temporary is removed and nothing appears.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.h"

namespace nlgran {

/// Calls write(temporary_path), then renames the temporary to `path`. `what` names the output in
/// the error ("run file", "prediction file", ...).
template <class Write>
void write_atomically(const std::string& path, const std::string& what, Write&& write) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the " + what + " (rename failed)");
  }
}

/// Create a directory if it is not there (its parent must exist).
inline void ensure_directory(const std::string& path) {
  if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) throw InputError(path + ": cannot create the directory");
}

/// A text file (JSON, Markdown, a gnuplot script) written atomically.
inline void write_text_file(const std::string& path, const std::string& what, const std::string& text) {
  write_atomically(path, what, [&](const std::string& tmp) {
    std::ofstream f(tmp);
    f << text;
    f.close();
    if (!f) throw InputError(path + ": cannot write the " + what);
  });
}

}  // namespace nlgran
