#include "renderer/preview/video_pipe.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/temp_registry.h"

extern char** environ;

namespace morphox {
namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::uint8_t srgb8(float linear) {
  const double v = std::clamp(double(linear), 0.0, 1.0);
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(s * 255.0));
}

}  // namespace

bool is_video_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".mp4" || ext == ".mov" || ext == ".webm";
}

std::string find_ffmpeg() {
  if (const char* forced = std::getenv("MORPHOX_FFMPEG")) {
    if (is_executable_file(forced)) return forced;
    throw VideoError(std::string("the ffmpeg program is needed for video previews, but "
                                 "$MORPHOX_FFMPEG names '") +
                     forced + "', which is not an executable file");
  }
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (is_executable_file(candidate)) return candidate;
  }
  throw VideoError(
      "the ffmpeg program is needed for video previews (.mp4, .mov, .webm) and is not "
      "installed: no 'ffmpeg' on $PATH (install Debian's ffmpeg package, set $MORPHOX_FFMPEG, "
      "or preview to .gif or .png instead)");
}

std::string to_srgb8_rgb(const Image& image) {
  std::string bytes(std::size_t(image.width()) * image.height() * 3, '\0');
  for (std::size_t i = 0, n = std::size_t(image.width()) * image.height(); i < n; ++i) {
    for (int c = 0; c < 3; ++c) bytes[i * 3 + c] = char(srgb8(image.pixels()[i * 4 + c]));
  }
  return bytes;
}

VideoPipe::VideoPipe(const std::string& ffmpeg, const std::string& path, int width, int height,
                     Rational fps)
    : path_(path), output_(path, /*sequential=*/false), width_(width), height_(height) {
  if (!output_.problem().empty()) throw VideoError(output_.problem());
  // A dying ffmpeg must surface as a write error, not kill this process.
  std::signal(SIGPIPE, SIG_IGN);
  const std::string ext = lower_extension(path);
  std::vector<std::string> args = {
      ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
      "-s", std::to_string(width) + "x" + std::to_string(height), "-framerate",
      std::to_string(fps.numerator) + "/" + std::to_string(fps.denominator), "-i", "pipe:0",
      // 4:2:0 video needs even sizes.
      "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"};
  if (ext == ".webm") {
    args.insert(args.end(), {"-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "32", "-deadline",
                             "realtime", "-cpu-used", "8"});
  } else {
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18"});
    if (ext == ".mp4" || ext == ".mov") args.insert(args.end(), {"-movflags", "+faststart"});
  }
  args.push_back(output_.write_path());

  int fds[2];
  if (::pipe(fds) != 0)
    throw VideoError(std::string("cannot start ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int spawned = posix_spawn(&child_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    child_ = -1;
    throw VideoError("cannot run '" + ffmpeg + "': " + std::strerror(spawned));
  }
  input_ = fds[1];
  register_temp_writer(child_);
}

VideoPipe::~VideoPipe() {
  if (child_ > 0) {
    ::kill(child_, SIGTERM);
    stop();
    int status = 0;
    while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    unregister_temp_writer(child_);
    output_.abandon();
  }
}

void VideoPipe::write(const Image& frame) {
  if (frame.width() != width_ || frame.height() != height_) {
    throw VideoError("video frames must all be " + std::to_string(width_) + "x" +
                     std::to_string(height_));
  }
  const std::string bytes = to_srgb8_rgb(frame);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(input_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw VideoError("ffmpeg stopped reading frames for '" + path_ + "' (see its message above)");
    }
    done += std::size_t(n);
  }
}

void VideoPipe::stop() {
  if (input_ >= 0) ::close(input_);
  input_ = -1;
}

bool VideoPipe::finish(const std::atomic<bool>* cancel) {
  stop();
  int status = 0;
  // ffmpeg encodes what it still holds and rewrites the file (+faststart): polled meanwhile.
  while (true) {
    const pid_t done = ::waitpid(child_, &status, WNOHANG);
    if (done == child_ || (done < 0 && errno != EINTR)) break;
    if (cancel && cancel->load()) return false;  // the destructor stops ffmpeg, removes the file
    ::usleep(10000);
  }
  unregister_temp_writer(child_);
  child_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    output_.abandon();
    throw VideoError("ffmpeg failed to write '" + path_ + "' (exit status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  const std::string temp = output_.write_path();
  if (const std::string problem = output_.commit(); !problem.empty()) {
    throw VideoError("cannot write '" + path_ + "' (from '" + temp + "'): " + problem);
  }
  return true;
}

}  // namespace morphox
