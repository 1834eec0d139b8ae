#pragma once
// How a driver offers checkpoints to whoever runs it (apps/ decides when and where to write).
// The driver asks `due()` every few hundred steps after the compaction; if true it serialises
// its complete state and hands it to `write`; then, if `stop()`, it throws RunStopped.
#include <functional>

#include "core/state_archive.h"

namespace nlgran::dem {

struct CheckpointHook {
  std::function<bool()> due;
  std::function<void(const StateWriter&)> write;
  std::function<bool()> stop;
};

}  // namespace nlgran::dem
