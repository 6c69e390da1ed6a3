// The suite's process environment: the user's cache (docs/tracing.md, "The traced-cage
// cache") is never written by a test. XDG_CACHE_HOME points at a folder of this run before any
// test starts, for the library's default cache and for every morphox process a test starts
// (they inherit it); the folder is removed at the end.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace {

class UserCacheInTempFolder : public ::testing::Environment {
 public:
  void SetUp() override {
    // A death test's child (the binary run again) keeps its parent's folder, which the parent
    // removes: the child ends without tearing down.
    const char* inherited = std::getenv("XDG_CACHE_HOME");
    if (inherited && std::string_view(inherited).find(kPrefix) != std::string_view::npos) return;
    folder_ = std::filesystem::temp_directory_path() / (kPrefix + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    ::setenv("XDG_CACHE_HOME", folder_.c_str(), 1);
  }
  void TearDown() override {
    std::error_code ec;
    if (!folder_.empty()) std::filesystem::remove_all(folder_, ec);
  }

 private:
  static constexpr const char* kPrefix = "morphox-test-cache-home-";
  std::filesystem::path folder_;
};

// Registered before gtest_main's RUN_ALL_TESTS, which owns and deletes it.
[[maybe_unused]] ::testing::Environment* const kUserCache =
    ::testing::AddGlobalTestEnvironment(new UserCacheInTempFolder);

}  // namespace
