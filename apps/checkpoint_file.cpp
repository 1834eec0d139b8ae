#include "apps/checkpoint_file.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "apps/commands.h"
#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"

namespace nlgran::apps {

namespace {
constexpr const char* kCheckpointFormat = "nlgran-checkpoint-5";  // 2: CRC-32 at the end; 3: transport sums; 4: one driver; 5: compact MSD snapshots

std::uint32_t checksum(const char* data, std::size_t size) { return crc32_of(data, size); }
}  // namespace

void write_checkpoint(const std::string& path, const Scene& scene, int threads,
                      const StateWriter& state) {
  StateWriter header;
  header.put(std::string(kCheckpointFormat));
  header.put(scene.source_text);
  header.put(geometry_key(scene.geometry));
  header.put(std::int64_t(threads));
  std::string bytes = header.bytes() + state.bytes();
  const std::uint32_t crc = checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  write_atomically(path, "checkpoint", [&](const std::string& tmp) {
    write_file_durably(tmp, bytes.data(), bytes.size(), path, "checkpoint");
  });
}

StateReader read_checkpoint(const std::string& path, const Scene& scene, int& threads) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": no checkpoint to resume from");
  std::ostringstream buffer;
  buffer << f.rdbuf();
  if (f.bad()) throw InputError(path + ": cannot read the checkpoint");
  std::string bytes = buffer.str();
  // the whole state is checked before any of it is used: a damaged checkpoint is refused
  std::uint32_t stored = 0;
  if (bytes.size() < sizeof stored) throw InputError(path + ": checkpoint is truncated");
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  bytes.resize(bytes.size() - sizeof stored);
  if (checksum(bytes.data(), bytes.size()) != stored)
    throw InputError(path +
                     ": checkpoint is damaged (its CRC-32 does not match; truncated or changed)");
  StateReader r(std::move(bytes), path);
  std::string format, text, geometry;
  std::int64_t t = 0;
  r.get(format);
  if (format != kCheckpointFormat)
    throw InputError(path + ": not an nlgran checkpoint (format '" + format + "')");
  r.get(text);
  r.get(geometry);
  r.get(t);
  if (text != scene.source_text)
    throw InputError(path +
                     ": the checkpoint was written for another scene (its text differs from " +
                     scene.source_path + ")");
  const int hardware = max_threads();  // the CPUs of every OpenMP place (see main.cpp)
  if (t < 1 || t > hardware)
    throw InputError(path + ": the checkpoint was written with " + std::to_string(t) +
                     " threads; this machine has " + std::to_string(hardware) +
                     " (a resumed run needs the same count)");
  threads = int(t);
  return r;
}

}  // namespace nlgran::apps
