#include "core/output_target.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "core/atomic_file.h"

namespace morphox {

namespace {

namespace fs = std::filesystem;

// As the kernel's own limit on a path's links (MAXSYMLINKS).
constexpr int kMaxLinks = 40;

const char* refused_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Writes all of `bytes` to `fd`; 0 or errno. SIGPIPE is held back in this thread meanwhile, and
// one it raised is taken back, so that a FIFO whose reader has gone gives EPIPE.
int write_all(int fd, std::string_view bytes) {
  sigset_t pipe_only, old;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  sigset_t pending;
  sigemptyset(&pending);
  ::sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  ::pthread_sigmask(SIG_BLOCK, &pipe_only, &old);
  int error = 0;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    done += std::size_t(n);
  }
  if (error == EPIPE && !was_pending) {
    const timespec now{0, 0};
    ::sigtimedwait(&pipe_only, nullptr, &now);
  }
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return error;
}

// Opens an existing stream for writing: never O_CREAT, so that a device or FIFO removed since
// it was classified is not replaced by a regular file written in place.
int open_stream(const std::string& path) {
  int fd;
  do {
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  } while (fd < 0 && errno == EINTR);
  return fd;
}

std::string copy_into_stream(const std::string& from, const OutputTarget& target) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return std::strerror(errno);
  const int out = open_stream(target.final_path);
  if (out < 0) {
    const int error = errno;
    ::close(in);
    return std::strerror(error);
  }
  std::vector<char> buffer(std::size_t(1) << 20);
  int error = 0;
  for (;;) {
    const ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = errno;
    if (n <= 0) break;
    if ((error = write_all(out, {buffer.data(), std::size_t(n)})) != 0) break;
  }
  ::close(in);
  if (::close(out) != 0 && error == 0 && errno != EINTR) error = errno;
  return error ? std::strerror(error) : "";
}

}  // namespace

OutputTarget classify_output_path(const std::string& path) {
  OutputTarget t;
  t.path = path;
  fs::path p(path);
  struct stat st {};
  bool exists = false;
  for (int links = 0;; ++links) {
    if (::lstat(p.c_str(), &st) != 0) break;  // nothing there (yet): a file to create
    if (!S_ISLNK(st.st_mode)) {
      exists = true;
      break;
    }
    if (links == kMaxLinks) {
      t.problem = "cannot write '" + path + "': " + std::strerror(ELOOP);
      return t;
    }
    std::error_code ec;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) {
      t.problem = "cannot write '" + path + "': " + ec.message();
      return t;
    }
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  t.final_path = p.string();
  if (!exists || S_ISREG(st.st_mode)) return t;
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    t.kind = OutputKind::stream;
    return t;
  }
  const std::string what = t.final_path == path
                               ? std::string("it is ") + refused_kind(st.st_mode)
                               : "it links to '" + t.final_path + "', " + refused_kind(st.st_mode);
  t.problem = "cannot write '" + path + "': " + what +
              " (outputs are regular files, character devices such as /dev/null, or FIFOs)";
  return t;
}

std::string write_to_stream(const OutputTarget& target, std::string_view bytes) {
  const int fd = open_stream(target.final_path);
  if (fd < 0) return std::strerror(errno);
  int error = write_all(fd, bytes);
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  return error ? std::strerror(error) : "";
}

StagedOutput::StagedOutput(const std::string& path, bool sequential)
    : target_(classify_output_path(path)) {
  if (!target_.problem.empty()) return;
  if (target_.kind == OutputKind::file) {
    write_path_ = temp_path_beside(target_.final_path);
    staged_ = true;
  } else if (sequential) {
    write_path_ = target_.final_path;
  } else {
    // Not beside the stream: /dev is no place for files. The given name's extension is kept,
    // as encoders choose their format by it.
    std::error_code ec;
    const fs::path folder = fs::temp_directory_path(ec);
    write_path_ =
        temp_path_beside(((ec ? fs::path("/tmp") : folder) / fs::path(path).filename()).string());
    staged_ = true;
  }
}

StagedOutput::~StagedOutput() {
  abandon();
}

std::string StagedOutput::commit() {
  if (!staged_) return "";
  staged_ = false;
  if (target_.kind == OutputKind::file) return rename_into_place(write_path_, target_.final_path);
  const std::string problem = copy_into_stream(write_path_, target_);
  remove_quietly(write_path_);
  return problem;
}

void StagedOutput::abandon() {
  if (staged_) remove_quietly(write_path_);
  staged_ = false;
}

}  // namespace morphox
