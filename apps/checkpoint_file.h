#pragma once
// The checkpoint of a run: RUN.h5.checkpoint beside the run file, written atomically (a killed
// run keeps the previous one). Binary: a header (format, scene text, geometry, thread count)
// then the driver's state (core/state_archive.h). Resuming refuses a checkpoint of another
// scene or thread count (the resumed run must end bit for bit where an unbroken one would).
#include <string>

#include "core/scene.h"
#include "core/state_archive.h"

namespace nlgran::apps {

inline std::string checkpoint_path(const std::string& run_path) { return run_path + ".checkpoint"; }

void write_checkpoint(const std::string& path, const Scene& scene, int threads, const StateWriter& state);

/// Reads and checks the header; returns the reader positioned at the driver's state and the
/// checkpoint's thread count.
StateReader read_checkpoint(const std::string& path, const Scene& scene, int& threads);

}  // namespace nlgran::apps
