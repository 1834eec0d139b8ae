#pragma once
// Outputs appear whole or not at all: write to a temporary name beside the target, then rename
// (atomic on one file system). On any failure the temporary is removed and nothing appears.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"

namespace nlgran {

/// Write `size` bytes to `path` (created or truncated), checking every write, the flush to the
/// disk (fsync) and the close; errors name `shown_as` and what the system said.
inline void write_file_durably(const std::string& path, const char* data, std::size_t size,
                               const std::string& shown_as, const std::string& what) {
  auto failure = [&](const char* step) {
    return InputError(shown_as + ": cannot write the " + what + " (" + step + ": " +
                      std::strerror(errno) + ")");
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw failure("open");
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const InputError e = failure("write");
      ::close(fd);
      throw e;
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0) {
    const InputError e = failure("fsync");
    ::close(fd);
    throw e;
  }
  if (::close(fd) != 0) throw failure("close");
}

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
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the " + what + " (rename: " + why + ")");
  }
}

/// Does `path` exist (any kind of file)?
inline bool path_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

/// Are `a` and `b` the same file (the same device and inode; false if either does not exist)?
inline bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

enum class OutputKind { file, directory };

/// Refuse, before any work, an output path that cannot or must not be written: empty, an
/// existing directory where a file is expected (or a file where a directory is), an existing
/// device, pipe or socket, one of the command's `inputs`, or in a directory we cannot write.
inline void check_output_path(const std::string& path, const std::string& what, OutputKind kind,
                              const std::vector<std::string>& inputs = {}) {
  if (path.empty()) throw InputError("the " + what + " path is empty");
  struct stat out {};
  if (::stat(path.c_str(), &out) == 0) {
    const bool dir = S_ISDIR(out.st_mode);
    if (kind == OutputKind::file && dir)
      throw InputError(path + ": is a directory, not a " + what + " to write");
    if (kind == OutputKind::directory && !dir)
      throw InputError(path + ": exists and is not a directory (" + what + ")");
    if (!dir && !S_ISREG(out.st_mode))
      throw InputError(
          path +
          ": is not a regular file (a device, pipe or socket): refusing to replace it with the " +
          what);
    for (const auto& in : inputs)
      if (same_file(in, path))
        throw InputError(path + ": is also an input (" + in + "): refusing to overwrite it with the " + what);
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  struct stat dir {};
  if (::stat(parent.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode))
    throw InputError(path + ": directory " + parent + " does not exist");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InputError(path + ": cannot write in directory " + parent);
}

/// Create a directory if it is not there (its parent must exist).
inline void ensure_directory(const std::string& path) {
  if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
    throw InputError(path + ": cannot create the directory");
}

/// A text file (JSON, Markdown, a gnuplot script) written atomically.
inline void write_text_file(const std::string& path, const std::string& what,
                            const std::string& text) {
  write_atomically(path, what, [&](const std::string& tmp) {
    write_file_durably(tmp, text.data(), text.size(), path, what);
  });
}

}  // namespace nlgran
