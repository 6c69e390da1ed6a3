#include "core/atomic_file.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <system_error>

namespace morphox {

std::string temp_path_beside(const std::string& path) {
  // Random bits rather than a thread id or counter: node-local ids repeat across the machines
  // of a farm that share an output folder.
  thread_local std::mt19937_64 random{std::random_device{}()};
  char suffix[17];
  std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
  const std::filesystem::path p(path);
  const std::string name = p.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" + suffix +
                           p.extension().string();
  return (p.parent_path() / name).string();
}

std::string rename_into_place(const std::string& temp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (!ec) return "";
  remove_quietly(temp);
  return ec.message();
}

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace morphox
