#pragma once
// Device nodes, FIFOs and sockets in a test's temp folder, for the tests of outputs that are
// not regular files (core/output_target.h). Device nodes need root (CI runs as root).

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace morphox::testing {

/// Makes a device node (S_IFCHR or S_IFBLK) at `path`; 0 or errno (EPERM when not root).
inline int make_device(const std::string& path, mode_t type, unsigned major, unsigned minor) {
  return ::mknod(path.c_str(), type | 0666, ::makedev(major, minor)) == 0 ? 0 : errno;
}

/// A character device with /dev/null's numbers: writes vanish, as into /dev/null.
inline int make_null_device(const std::string& path) {
  return make_device(path, S_IFCHR, 1, 3);
}

/// lstat's file type of `path` (S_IFREG, S_IFCHR, S_IFIFO, S_IFLNK, …); 0 if nothing is there.
inline mode_t file_type(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

/// The temp files (names with ".tmp-", as temp_path_beside makes them) anywhere under `dir`.
inline std::vector<std::string> temp_files_under(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp-") != std::string::npos) found.push_back(it->path().string());
  }
  return found;
}

/// The temp files in the system's temp folder (where a stream's output is staged when its
/// encoder seeks) for outputs named `stem`.EXT, or if `stem` is empty, those of this process.
inline std::vector<std::string> staged_temp_files(const std::string& stem = "") {
  std::vector<std::string> found;
  // append, not "-" + …: GCC 12 warns falsely (-Wrestrict) about the operator+ form.
  const std::string pid = std::string("-").append(std::to_string(::getpid())).append("-");
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(std::filesystem::temp_directory_path(), ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool ours = stem.empty() ? name.find(".tmp-") != std::string::npos &&
                                         name.find(pid) != std::string::npos
                                   : name.rfind(stem + ".tmp-", 0) == 0;
    if (ours) found.push_back(it->path().string());
  }
  return found;
}

/// A FIFO at `path` and a thread reading everything written into it. A write end is held
/// open until bytes() so that the reader sees no end of file before the writer under test
/// has come and gone; if that writer never opened the FIFO (it replaced it instead), bytes()
/// returns what arrived: nothing.
class FifoReader {
 public:
  explicit FifoReader(const std::string& path) {
    if (::mkfifo(path.c_str(), 0666) != 0) return;
    read_fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    keep_fd_ = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (read_fd_ < 0 || keep_fd_ < 0) return;
    ::fcntl(read_fd_, F_SETFL, ::fcntl(read_fd_, F_GETFL) & ~O_NONBLOCK);
    reader_ = std::thread([this] {
      char buffer[65536];
      for (;;) {
        const ssize_t n = ::read(read_fd_, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        bytes_.append(buffer, std::size_t(n));
      }
    });
  }
  ~FifoReader() { bytes(); }
  FifoReader(const FifoReader&) = delete;
  FifoReader& operator=(const FifoReader&) = delete;

  /// The FIFO was made and is being read; call before writing.
  bool ok() const { return reader_.joinable(); }

  /// Everything written into the FIFO so far, once its writers have closed it.
  const std::string& bytes() {
    if (keep_fd_ >= 0) ::close(keep_fd_);
    keep_fd_ = -1;
    if (reader_.joinable()) reader_.join();
    if (read_fd_ >= 0) ::close(read_fd_);
    read_fd_ = -1;
    return bytes_;
  }

 private:
  int read_fd_ = -1;
  int keep_fd_ = -1;
  std::string bytes_;
  std::thread reader_;
};

/// A unix socket bound at `path`, closed (the name left) when destroyed.
class BoundSocket {
 public:
  explicit BoundSocket(const std::string& path) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (fd_ < 0 || path.size() >= sizeof address.sun_path) return;
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    bound_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  }
  ~BoundSocket() {
    if (fd_ >= 0) ::close(fd_);
  }
  BoundSocket(const BoundSocket&) = delete;
  BoundSocket& operator=(const BoundSocket&) = delete;
  bool ok() const { return bound_; }

 private:
  int fd_ = -1;
  bool bound_ = false;
};

}  // namespace morphox::testing
