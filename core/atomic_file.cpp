#include "core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <system_error>

#include "core/output_target.h"
#include "core/temp_registry.h"
#include "morphox/files.h"

namespace morphox {

namespace {

namespace fs = std::filesystem;

// Where this process's pid means something, as it goes into temp names: the machine's name (at
// most 64 characters of [A-Za-z0-9._-], anything else as '_', so a file name never gains a
// '/'), then `~` and the pid namespace's inode: containers with one host name but their own
// pids (host networking) must not judge each other's pids.
const std::string& pid_owner_for_names() {
  static const std::string owner = [] {
    char name[256] = {};
    std::string h = ::gethostname(name, sizeof name - 1) == 0 ? name : "";
    h = h.substr(0, 64);
    for (char& c : h) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
      if (!keep) c = '_';
    }
    if (h.empty()) h = "localhost";
    std::error_code ec;
    const std::string ns = fs::read_symlink("/proc/self/ns/pid", ec).string();  // pid:[N]
    const std::size_t open = ns.find('['), close = ns.find(']');
    if (!ec && open != std::string::npos && close != std::string::npos && close > open + 1) {
      h.append("~").append(ns, open + 1, close - open - 1);
    }
    return h;
  }();
  return owner;
}

bool all_of_chars(const std::string& s, const char* allowed) {
  return !s.empty() && s.find_first_not_of(allowed) == std::string::npos;
}

struct TempName {
  std::string final_name;  ///< the name it would have been renamed to
  long pid = 0;
};

// `<stem>.tmp-<this machine and pid namespace>-<pid>-<16 hex><ext>` split into stem + ext and
// pid; false for any other name, including temp names from other machines or containers.
bool parse_own_host_temp_name(const std::string& name, TempName& out) {
  const fs::path p(name);
  const std::string ext = p.extension().string();
  std::string body = name.substr(0, name.size() - ext.size());
  if (body.size() < 17 || body[body.size() - 17] != '-') return false;
  if (!all_of_chars(body.substr(body.size() - 16), "0123456789abcdef")) return false;
  body.resize(body.size() - 17);
  const std::size_t dash = body.rfind('-');
  if (dash == std::string::npos) return false;
  const std::string pid = body.substr(dash + 1);
  if (!all_of_chars(pid, "0123456789") || pid.size() > 9) return false;
  body.resize(dash);
  const std::string marker = ".tmp-" + pid_owner_for_names();
  if (body.size() <= marker.size() ||
      body.compare(body.size() - marker.size(), marker.size(), marker) != 0) {
    return false;
  }
  out.final_name = body.substr(0, body.size() - marker.size()) + ext;
  out.pid = std::stol(pid);
  return true;
}

// Only ESRCH proves the process is gone; EPERM is a live process of another user.
bool process_is_gone(long pid) {
  return pid > 0 && pid != long(::getpid()) && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string temp_path_beside(const std::string& path) {
  // Random bits rather than a thread id or counter: node-local ids repeat across the machines
  // of a farm that share an output folder.
  thread_local std::mt19937_64 random{std::random_device{}()};
  char suffix[17];
  std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
  const fs::path p(path);
  const std::string name = p.stem().string() + ".tmp-" + pid_owner_for_names() + "-" +
                           std::to_string(::getpid()) + "-" + suffix + p.extension().string();
  std::string temp = (p.parent_path() / name).string();
  register_temp_file(temp);  // before it exists: see temp_registry.h
  return temp;
}

std::vector<std::string> orphaned_temp_files(const std::vector<std::string>& paths) {
  // One listing per folder, however many frames it holds.
  std::map<fs::path, std::set<std::string>> names_by_folder;
  for (const std::string& path : paths) {
    const fs::path p(path);
    names_by_folder[p.parent_path()].insert(p.filename().string());
  }
  std::vector<std::string> orphans;
  for (const auto& [folder, names] : names_by_folder) {
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      TempName temp;
      if (!parse_own_host_temp_name(it->path().filename().string(), temp)) continue;
      if (names.count(temp.final_name) == 0 || !process_is_gone(temp.pid)) continue;
      orphans.push_back((folder / it->path().filename()).string());
    }
  }
  std::sort(orphans.begin(), orphans.end());
  return orphans;
}

std::string rename_into_place(const std::string& temp, const std::string& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (!ec) {
    unregister_temp_file(temp);
    return "";
  }
  remove_quietly(temp);
  return ec.message();
}

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
  unregister_temp_file(path);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::string target = path.string();
  StagedOutput output(target, /*sequential=*/true);
  if (!output.problem().empty()) throw std::runtime_error(output.problem());
  std::string problem;
  if (output.target().kind == OutputKind::stream) {
    // Nothing to stage: the bytes are already whole.
    problem = write_to_stream(output.target(), bytes);
  } else {
    // A temp file that cannot be created (no such folder) is left to the rename to explain.
    std::ofstream out(output.write_path(), std::ios::binary);
    if (out) {
      errno = 0;
      out.write(bytes.data(), std::streamsize(bytes.size()));
      out.close();
      if (!out) problem = errno != 0 ? std::strerror(errno) : "write failed";
    }
    if (problem.empty()) problem = output.commit();  // else the temp goes with `output`
  }
  if (!problem.empty()) throw std::runtime_error("cannot write '" + target + "': " + problem);
}

}  // namespace morphox
