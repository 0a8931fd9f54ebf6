// Video files by piping raw RGBA frames to ffmpeg (docs/toolchain.md "Video and plots"): MP4 with
// libx264 (yuv420p, faststart) or an animated GIF through ffmpeg's two-pass palette filter. ffmpeg
// runs as a child process with its arguments passed directly (no shell); it writes a temporary
// file beside the target, renamed over it only when ffmpeg succeeds.
#pragma once

#include <filesystem>
#include <string>

#include "render/image.h"

namespace sideswipe::render {

enum class VideoFormat { kMp4, kGif };

/// The format `path`'s extension names (.mp4, .gif). Throws core::InputError for any other.
VideoFormat VideoFormatOf(const std::filesystem::path& path);

class VideoWriter {
 public:
  /// Starts ffmpeg writing `path` from `width_px` x `height_px` frames at `fps` frames a second.
  /// Throws core::InputError when ffmpeg cannot be started.
  VideoWriter(const std::filesystem::path& path, int width_px, int height_px, double fps);
  /// Abandons an unfinished video (kills nothing: closes the pipe and removes the temporary).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame; its size must be the writer's. Throws core::ModelError when ffmpeg quit.
  void Write(const Image& frame);
  /// Closes the stream, waits for ffmpeg and moves the file into place. Throws core::ModelError
  /// when ffmpeg failed.
  void Finish();

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  int width_px_ = 0;
  int height_px_ = 0;
  int pipe_fd_ = -1;
  int pid_ = -1;
};

}  // namespace sideswipe::render
