#pragma once
// Running the morphox binary from end-to-end tests.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace morphox::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs `morphox ARGS` with `stdin_text` on its standard input and `env` (e.g. "A=1 B=2")
/// in its environment; its output files live in `dir`. `binary`: another morphox executable
/// (e.g. a copy elsewhere).
inline CommandResult run_cli(const std::string& args, const TempDir& dir,
                             const std::string& stdin_text = "", const std::string& env = "",
                             const std::string& binary = MORPHOX_BINARY) {
  // No input file unless there is input: some tests count the files in `dir`.
  std::string in = "/dev/null";
  if (!stdin_text.empty()) {
    in = dir.file("stdin.txt");
    std::ofstream(in) << stdin_text;
  }
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command =
      env + " " + binary + " " + args + " <" + in + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// Starts `morphox ARGS…` with its standard output on a pipe, whose read end is returned in
/// `out_fd`, and its standard error discarded (or, with `with_stderr`, on the same pipe);
/// returns its pid (-1 on failure). For tests that signal a render while it runs.
inline pid_t spawn_cli(const std::vector<std::string>& args, int& out_fd,
                       bool with_stderr = false) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(with_stderr ? pipe_fds[1] : null_fd, STDERR_FILENO);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    std::vector<char*> argv{const_cast<char*>(MORPHOX_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(MORPHOX_BINARY, argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  out_fd = pipe_fds[0];
  return pid;
}

/// Appends what `fd` gives to `out`: until a whole line has arrived (`first_line`), or until
/// it closes.
inline void read_output(int fd, std::string& out, bool first_line) {
  char buffer[4096];
  while (!first_line || out.find('\n') == std::string::npos) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, std::size_t(n));
  }
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace morphox::testing
