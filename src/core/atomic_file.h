// Atomic file output: content is written to a temporary file in the destination's folder, flushed
// and then renamed over the destination, so a reader sees the old file or the whole new one, never
// a partial write; on any error the temporary is removed and nothing is left behind.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace sideswipe::core {

/// Writes `path` atomically with what `write` puts into the stream. Throws InputError when the
/// folder is not writable or the write fails; exceptions from `write` propagate after clean-up.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// Writes `contents` to `path` atomically.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace sideswipe::core
