#pragma once
// Shared helpers for renderer and end-to-end tests: synthetic images and scenes, temp folders.

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "morphox/image.h"
#include "morphox/scene.h"

namespace morphox::testing {

/// True when the suite is built with sanitizers (-DMORPHOX_SANITIZE, the sanitized_suite CTest
/// entry), which also instrument the morphox the CLI tests run: tests skip assertions on how
/// long something takes there, and keep every other.
#ifdef MORPHOX_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// A smooth, non-symmetric test image with varying alpha (linear, premultiplied).
inline Image pattern_image(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      const float a = 0.5f + 0.5f * float((x * 7 + y * 3) % 11) / 10.0f;
      p[0] = a * float(x) / float(width);
      p[1] = a * float(y) / float(height);
      p[2] = a * float((x ^ y) & 15) / 15.0f;
      p[3] = a;
    }
  }
  return image;
}

/// A scene on a `width` × `height` source with the given rest cage; forward, mean value.
/// A non-convex 8-vertex cage inside a 64 × 48 source (pattern_image(64, 48)).
inline std::vector<Vec2> arrow_cage() {
  return {{6, 8}, {30, 4}, {58, 10}, {50, 24}, {59, 42}, {32, 36}, {20, 44}, {10, 30}};
}

inline Scene make_scene(std::vector<Vec2> cage, Exterior exterior = Exterior::deform,
                        Filter filter = Filter::bilinear) {
  Scene scene;
  scene.cage = std::move(cage);
  scene.coordinates.exterior = exterior;
  scene.sampling.filter = filter;
  scene.timeline.frames = {1};
  return scene;
}

/// The bytes of the file at `path` ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// A fresh, empty folder for one test, removed when the object goes away.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("morphox-test-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The names in folder `dir`, sorted (none if it does not exist).
inline std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

inline double max_abs_difference(const Image& a, const Image& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i) {
    m = std::max(m, double(std::abs(a.pixels()[i] - b.pixels()[i])));
  }
  return m;
}

/// The process's resident memory, and its peak since the last reset_peak_memory(), in bytes
/// (Linux's VmRSS and VmHWM); 0 where /proc cannot tell.
inline std::int64_t proc_status_bytes(const std::string& field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with(field + ":")) return std::stoll(line.substr(field.size() + 1)) * 1024;
  }
  return 0;
}

/// How far `f` raised the process's resident memory at its peak, in bytes: what it touched,
/// not what it only allocated. The peak is reset first (/proc/self/clear_refs).
template <typename F>
std::int64_t peak_memory_growth(F&& f) {
  std::ofstream("/proc/self/clear_refs") << "5";
  const std::int64_t before = proc_status_bytes("VmRSS");
  f();
  return proc_status_bytes("VmHWM") - before;
}

/// Whether this build runs under AddressSanitizer, whose shadow memory counts as resident.
inline constexpr bool kAddressSanitizer =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

}  // namespace morphox::testing
