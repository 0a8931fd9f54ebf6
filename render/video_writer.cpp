// ffmpeg pipe (see video_writer.h).
#include "render/video_writer.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>

#include "core/errors.h"

extern char** environ;

namespace sideswipe::render {

VideoFormat VideoFormatOf(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".mp4") return VideoFormat::kMp4;
  if (ext == ".gif") return VideoFormat::kGif;
  throw core::InputError("--out", "\"" + path.string() + "\"", "a .mp4 or .gif file or a folder/");
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width_px, int height_px, double fps)
    : path_(path), temporary_(path.string() + ".part"), width_px_(width_px), height_px_(height_px) {
  const VideoFormat format = VideoFormatOf(path);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args = {
      "ffmpeg",     "-hide_banner", "-loglevel",
      "error",      "-nostats",     "-y",
      "-f",         "rawvideo",     "-pix_fmt",
      "rgba",       "-s",           std::to_string(width_px) + "x" + std::to_string(height_px),
      "-framerate", rate,           "-i",
      "-"};
  if (format == VideoFormat::kMp4) {
    // yuv420p needs even sizes: pad an odd width or height by one pixel.
    for (const char* a :
         {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium", "-crf",
          "23", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"}) {
      args.emplace_back(a);
    }
  } else {
    for (const char* a : {"-vf",
                          "split[a][b];[a]palettegen=stats_mode=diff[p];"
                          "[b][p]paletteuse=dither=bayer:bayer_scale=4:diff_mode=rectangle",
                          "-f", "gif"}) {
      args.emplace_back(a);
    }
  }
  args.push_back(temporary_.string());

  int fds[2];
  if (pipe(fds) != 0) throw core::InputError("ffmpeg: cannot create a pipe");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    throw core::InputError("ffmpeg: cannot start it (is ffmpeg installed? scripts/setup)");
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
  // A quitting ffmpeg must give EPIPE on write, not kill the process.
  signal(SIGPIPE, SIG_IGN);
}

VideoWriter::~VideoWriter() {
  if (pipe_fd_ >= 0) close(pipe_fd_);
  if (pid_ > 0) {
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void VideoWriter::Write(const Image& frame) {
  if (frame.width != width_px_ || frame.height != height_px_ || pipe_fd_ < 0) {
    throw core::ModelError("video: frame of " + std::to_string(frame.width) + "x" +
                           std::to_string(frame.height) + " px for a " + std::to_string(width_px_) +
                           "x" + std::to_string(height_px_) + " stream");
  }
  const std::uint8_t* data = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = write(pipe_fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw core::ModelError("ffmpeg stopped reading frames for " + path_.string());
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

void VideoWriter::Finish() {
  if (pipe_fd_ >= 0) close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  if (pid_ > 0) waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw core::ModelError("ffmpeg failed writing " + path_.string());
  }
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw core::InputError(path_.string() + ": cannot move the video into place");
}

}  // namespace sideswipe::render
