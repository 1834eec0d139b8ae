#include "apps/checkpoint_file.h"

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace nlgran::apps {

namespace {
constexpr const char* kCheckpointFormat = "nlgran-checkpoint-1";
}

void write_checkpoint(const std::string& path, const Scene& scene, int threads, const StateWriter& state) {
  StateWriter header;
  header.put(std::string(kCheckpointFormat));
  header.put(scene.source_text);
  header.put(geometry_key(scene.geometry));
  header.put(std::int64_t(threads));
  write_atomically(path, "checkpoint", [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f.write(header.bytes().data(), std::streamsize(header.bytes().size()));
    f.write(state.bytes().data(), std::streamsize(state.bytes().size()));
    f.close();
    if (!f) throw InputError(path + ": cannot write the checkpoint");
  });
}

StateReader read_checkpoint(const std::string& path, const Scene& scene, int& threads) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": no checkpoint to resume from");
  std::ostringstream bytes;
  bytes << f.rdbuf();
  StateReader r(bytes.str(), path);
  std::string format, text, geometry;
  std::int64_t t = 0;
  r.get(format);
  if (format != kCheckpointFormat) throw InputError(path + ": not an nlgran checkpoint (format '" + format + "')");
  r.get(text);
  r.get(geometry);
  r.get(t);
  if (text != scene.source_text)
    throw InputError(path + ": the checkpoint was written for another scene (its text differs from " +
                     scene.source_path + ")");
  threads = int(t);
  return r;
}

}  // namespace nlgran::apps
