/// @file atomic_file.h
/// Files that a restarted process takes over (the scheduler's checkpoint, RS4's background): written so that a
/// reader or a restart sees the old content or the new, never a torn file.
#pragma once

#include <string>

namespace rossini_core {

/// Writes `bytes` to `path` atomically: `path`.tmp, flushed and fsync'ed, then renamed over `path`; creates the
/// directory. Throws std::runtime_error naming the path and the reason.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace rossini_core
