// A command's single output file (`vehicle new`, `case new`, `synth`, `render --out FILE`),
// written whole or not at all (docs/outputs.md). The constructor makes every check before the
// work starts (core/output_place.h: never over an input, never over an existing file without
// --force) and takes the destination's lock; the content goes to a partial file beside it, which
// Commit() renames into place (without --force, refusing a file that appeared meanwhile).
//
//   core::OutputFile file(out, request);         // refuses before any work
//   file.Write(text);  or  Render(file.partial());
//   file.Commit();                               // out is now the new file
#pragma once

#include <filesystem>
#include <memory>
#include <string_view>

#include "core/output_lock.h"
#include "core/output_place.h"

namespace sideswipe::core {

class OutputFile {
 public:
  OutputFile(const std::filesystem::path& destination, OutputRequest request);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& destination() const { return destination_; }
  /// Where a writer that needs a path (ffmpeg, libpng) writes the content; it keeps the
  /// destination's extension.
  const std::filesystem::path& partial() const { return partial_; }

  /// Renames the partial file into place. Throws InputError when it cannot.
  void Commit();
  /// Writes `contents` to the partial file (Commit() puts it in place).
  void Write(std::string_view contents);

 private:
  std::filesystem::path destination_;
  OutputRequest request_;
  CreatedFolders created_;
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path partial_;
  bool committed_ = false;
};

}  // namespace sideswipe::core
