// Faults a farm render meets: the process killed mid-render, two chunks writing one folder at
// once, and a coordinate cache folder that cannot be written, is full, or holds a corrupt or
// foreign entry. Each ends with frames byte-identical to an undisturbed render.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::files_in;
using testing::slurp;
using testing::TempDir;

CommandResult run(const std::string& args, const TempDir& dir, const std::string& env = "") {
  return testing::run_cli(args, dir, "", env);
}

bool is_temp_name(const std::string& name) {
  return name.find(".tmp-") != std::string::npos;
}

// 12 frames of a 192×128 source under an eight-vertex cage turning by `degrees`, to
// out/f.####.png. Harmonic, whose mesh is refined for the coordinates rather than the poses,
// so that a cache entry (about 1 MB) is larger than a frame, as the full-cache case needs.
std::string fault_scene(const TempDir& dir, double degrees = 30.0) {
  if (!fs::exists(dir.file("src.png"))) {
    write_frame(dir.file("src.png"), testing::pattern_image(192, 128), {});
  }
  const std::string path = dir.file("scene-" + std::to_string(int(degrees)) + ".yaml");
  std::ofstream(path) << "morphox: 1\n"
                         "image: src.png\n"
                         "cage: [[20, 20], [96, 6], [172, 20], [186, 64], [172, 108],\n"
                         "       [96, 122], [20, 108], [6, 64]]\n"
                         "coordinates: {method: harmonic}\n"
                         "timeline:\n"
                         "  frames: 1-12\n"
                         "  keys:\n"
                         "    - {frame: 1, pose: rest}\n"
                         "    - {frame: 12, pose: {rotate: {degrees: "
                      << degrees
                      << "}}}\n"
                         "output: {path: out/f.####.png}\n";
  return path;
}

// Every frame of `ref` is in `out` with the same bytes; returns the names in `out` that are not
// final frames.
std::vector<std::string> compare_frames(const TempDir& dir, const std::string& ref,
                                        const std::string& out) {
  const std::vector<std::string> names = files_in(dir.path() / ref);
  EXPECT_EQ(names.size(), 12u);
  for (const std::string& n : names) {
    EXPECT_EQ(slurp(dir.file(out + "/" + n)), slurp(dir.file(ref + "/" + n))) << out << "/" << n;
  }
  std::vector<std::string> others;
  for (const std::string& n : files_in(dir.path() / out)) {
    if (!std::binary_search(names.begin(), names.end(), n)) others.push_back(n);
  }
  return others;
}

void render_reference(const TempDir& dir, const std::string& scene) {
  const CommandResult r = run("render " + scene + " -q -o " + dir.file("ref/f.####.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

std::vector<std::string> temp_names(const std::vector<std::string>& names) {
  std::vector<std::string> temps;
  std::copy_if(names.begin(), names.end(), std::back_inserter(temps), is_temp_name);
  return temps;
}

// Renders `scene` to out/ in a child process and SIGKILLs it (no handler runs, nothing is
// cleaned up) at a moment when at least `complete` frames are final and a frame's temp file is
// being written: the child is stopped (SIGSTOP) whenever a temp file is seen, and killed only if
// one is still there once it stands still, else continued. Returns out/'s names at the kill, or
// nothing if the render finished first (this process was not scheduled in time; try again).
std::optional<std::vector<std::string>> kill_while_a_frame_is_written(const TempDir& dir,
                                                                      const std::string& scene,
                                                                      std::size_t complete) {
  int out_fd = -1;
  const pid_t pid = testing::spawn_cli({"render", scene, "-q", "--threads", "2"}, out_fd);
  EXPECT_GT(pid, 0);
  if (pid <= 0) return std::nullopt;
  ::close(out_fd);
  // Only a hung render meets this: it fails the test rather than stalling the suite.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  bool reaped = false;  // never signal a pid after its process is gone (it may be reused)
  while (!reaped && std::chrono::steady_clock::now() < give_up) {
    std::vector<std::string> names = files_in(dir.path() / "out");
    const std::size_t temps = temp_names(names).size();
    if (temps > 0 && names.size() - temps >= complete) {
      ::kill(pid, SIGSTOP);
      EXPECT_EQ(::waitpid(pid, &status, WUNTRACED), pid);
      if (!WIFSTOPPED(status)) return std::nullopt;  // it ended just before the stop
      names = files_in(dir.path() / "out");
      if (!temp_names(names).empty()) {
        ::kill(pid, SIGKILL);
        EXPECT_EQ(::waitpid(pid, &status, 0), pid);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
        return names;
      }
      ::kill(pid, SIGCONT);  // the frame was renamed in between: wait for the next one
    }
    reaped = ::waitpid(pid, &status, WNOHANG) == pid;
    ::usleep(200);
  }
  if (!reaped) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ADD_FAILURE() << "the render hung";
  }
  return std::nullopt;
}

TEST(CliFaults, SigkillWhileAFrameIsWrittenThenSkipExistingGivesIdenticalFramesAndNoDebris) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  // Kill points early, midway and late in the sequence; each rerun resumes the killed one.
  for (const std::size_t complete : {1u, 4u, 8u}) {
    SCOPED_TRACE("killed after " + std::to_string(complete) + " complete frames");
    std::optional<std::vector<std::string>> killed;
    for (int attempt = 0; attempt < 5 && !killed; ++attempt) {
      fs::remove_all(dir.path() / "out");
      killed = kill_while_a_frame_is_written(dir, scene, complete);
    }
    ASSERT_TRUE(killed) << "five renders finished before they could be killed";
    const std::vector<std::string>& at_kill = *killed;
    ASSERT_FALSE(temp_names(at_kill).empty());
    ASSERT_LT(at_kill.size() - temp_names(at_kill).size(), 12u);
    // Whatever has a final name is complete: the reference's bytes.
    for (const std::string& n : at_kill) {
      if (!is_temp_name(n)) {
        EXPECT_EQ(slurp(dir.file("out/" + n)), slurp(dir.file("ref/" + n))) << n;
      }
    }
    // A temp file of a live writer (this test process) for a frame the rerun renders: another
    // render writing into the folder now, which the rerun must not disturb.
    std::string live;
    for (int f = 12; f >= 1 && live.empty(); --f) {
      const std::string frame =
          dir.file("out/f." + std::string(f < 10 ? "000" : "00") + std::to_string(f) + ".png");
      if (!fs::exists(frame)) live = temp_path_beside(frame);
    }
    std::ofstream(live) << "\x89PNG\r\n";

    const CommandResult resume = run("render " + scene + " -q --skip-existing", dir);
    ASSERT_EQ(resume.exit_code, 0) << resume.err;
    // Every frame as the undisturbed render; the killed render's temp files are gone, the live
    // writer's is untouched, and the rerun left none of its own.
    EXPECT_EQ(compare_frames(dir, "ref", "out"),
              std::vector<std::string>{fs::path(live).filename()});
    EXPECT_EQ(slurp(live), "\x89PNG\r\n");
  }
}

TEST(CliFaults, TwoChunksAtOnceIntoOneFolderAndOneCacheCollideOnNothing) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  const std::string common = std::string(MORPHOX_BINARY) + " render " + scene + " -q --cache " +
                             dir.file("cache") + " --chunk ";
  const std::string both = common + "1/2 & " + common + "2/2 & wait";
  ASSERT_EQ(std::system(("sh -c '" + both + "'").c_str()), 0);
  EXPECT_TRUE(compare_frames(dir, "ref", "out").empty());
  // Both stored the same entry (or one found the other's): one complete file, no temp files.
  const std::vector<std::string> cache = files_in(dir.path() / "cache");
  ASSERT_EQ(cache.size(), 1u);
  EXPECT_FALSE(is_temp_name(cache[0]));
  const CommandResult hit = run("render " + scene + " -v --progress none --overwrite --cache " +
                                    dir.file("cache") + " --frames 5",
                                dir);
  ASSERT_EQ(hit.exit_code, 0) << hit.err;
  EXPECT_NE(hit.err.find("coordinate cache hit"), std::string::npos) << hit.err;
}

// The render succeeds with a warning whenever the cache cannot serve or keep the entry.
void expect_render_with_warning(const TempDir& dir, const std::string& scene,
                                const std::string& cache, const std::string& warning,
                                const std::string& prefix = "") {
  fs::remove_all(dir.path() / "out");
  const std::string command = "render " + scene + " --progress none --cache " + cache;
  const CommandResult r = run(command, dir, prefix);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
  EXPECT_TRUE(compare_frames(dir, "ref", "out").empty());
}

TEST(CliFaults, CacheFolderThatCannotBeCreatedOrIsFullOnlyWarns) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  std::ofstream(dir.file("file")) << "not a folder\n";
  expect_render_with_warning(dir, scene, dir.file("file/cache"),
                             "morphox: warning: coordinate cache not written: cannot create '" +
                                 dir.file("file/cache") + "'");
  // Full: a file size limit below the entry's 1.3 MB and above a frame's 70 kB (with SIGXFSZ
  // ignored, the write fails with EFBIG as on a full disk with ENOSPC).
  expect_render_with_warning(dir, scene, dir.file("cache"), "File too large",
                             "trap \"\" XFSZ; ulimit -f 400;");
  EXPECT_TRUE(files_in(dir.path() / "cache").empty());
}

// Renders frame 1 of `scene` (to a scratch folder) with the cache `dir`/`cache`; returns the
// path of the one entry it stored.
std::string stored_entry(const TempDir& dir, const std::string& scene, const std::string& cache) {
  const CommandResult r =
      run("render " + scene + " -q --frames 1 -o " + dir.file("scratch-" + cache + "/f.####.png") +
              " --cache " + dir.file(cache),
          dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> names = files_in(dir.path() / cache);
  EXPECT_EQ(names.size(), 1u);
  return names.empty() ? "" : dir.file(cache + "/" + names[0]);
}

// A shared cache folder this user may read but not write: entries are used, none are added.
TEST(CliFaults, ReadOnlyCacheFolderIsReadButNotWritten) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  const std::string cache = dir.file("cache");
  fs::create_directories(cache);
  // Root may write anywhere, so the render runs as `nobody` then (and the test folder is opened
  // to it); otherwise the folder loses its write permission.
  std::string as_reader;
  if (::geteuid() == 0) {
    // `nobody` must reach the program and its library: not so in a build under /root (0700).
    for (fs::path p = fs::path(MORPHOX_BINARY).parent_path(); !p.empty() && p != p.root_path();
         p = p.parent_path()) {
      if ((fs::status(p).permissions() & fs::perms::others_exec) == fs::perms::none) {
        GTEST_SKIP() << "run as root, and 'nobody' cannot reach " << MORPHOX_BINARY << " ("
                     << p << " is closed to others)";
      }
    }
    as_reader = "setpriv --reuid=65534 --regid=65534 --clear-groups";
    fs::permissions(dir.path(), fs::perms::all);
  } else {
    fs::permissions(cache, fs::perms::owner_read | fs::perms::owner_exec);
  }
  expect_render_with_warning(dir, scene, cache, "coordinate cache not written: cannot write '",
                             as_reader);
  EXPECT_TRUE(files_in(cache).empty());
  // With an entry in it (put there by its owner), the read-only cache is a hit.
  const fs::perms readable = fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec;
  fs::permissions(cache, readable);
  stored_entry(dir, scene, "cache");
  if (::geteuid() != 0) fs::permissions(cache, fs::perms::owner_read | fs::perms::owner_exec);
  fs::remove_all(dir.path() / "out");
  const CommandResult hit =
      run("render " + scene + " -v --progress none --cache " + cache, dir, as_reader);
  EXPECT_EQ(hit.exit_code, 0) << hit.err;
  EXPECT_NE(hit.err.find("coordinate cache hit"), std::string::npos) << hit.err;
  EXPECT_TRUE(compare_frames(dir, "ref", "out").empty());
  fs::permissions(cache, fs::perms::owner_all);
}

TEST(CliFaults, CorruptCacheEntriesAreIgnoredWithAWarningAndReplaced) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  const std::string entry = stored_entry(dir, scene, "cache");
  const std::string good = slurp(entry);
  ASSERT_GT(good.size(), 100000u);
  auto replace_entry = [&](const std::string& bytes) {
    fs::remove_all(entry);
    std::ofstream(entry, std::ios::binary) << bytes;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;  // in the payload: the checksum catches it
  std::string header_only = good.substr(0, 64);
  std::string longer = good + "trailing bytes";
  const std::vector<std::pair<std::string, std::string>> corruptions = {
      {"a flipped bit", flipped},
      {"truncated", good.substr(0, good.size() - 1000)},
      {"only a header", header_only},
      {"trailing bytes", longer},
      {"empty", ""},
      {"garbage", std::string(good.size(), 'x')},
  };
  const std::string warning = "morphox: warning: coordinate cache entry in '" + dir.file("cache") +
                              "' is corrupt; ignored it and computed the coordinates (the entry "
                              "is replaced)";
  for (const auto& [what, bytes] : corruptions) {
    SCOPED_TRACE(what);
    replace_entry(bytes);
    // Two frames are enough to see the coordinates are right (the first and the most turned).
    const CommandResult r = run("render " + scene + " --progress none --overwrite --frames 1,12" +
                                    " --cache " + dir.file("cache"),
                                dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
    for (const std::string n : {"f.0001.png", "f.0012.png"}) {
      EXPECT_EQ(slurp(dir.file("out/" + n)), slurp(dir.file("ref/" + n))) << n;
    }
    EXPECT_EQ(slurp(entry), good);  // rebuilt and stored again, byte-identical
  }
  // A folder where the entry should be: ignored, and the entry cannot be stored over it.
  fs::remove(entry);
  fs::create_directories(entry + "/inside");
  expect_render_with_warning(dir, scene, dir.file("cache"), "coordinate cache not written");
}

// An entry of another scene under this scene's name (copied by hand, or a hash collision) is
// never used: its stored key inputs differ.
TEST(CliFaults, AnotherScenesEntryUnderThisNameIsNotUsed) {
  TempDir dir;
  const std::string scene = fault_scene(dir);
  render_reference(dir, scene);
  const std::string other = fault_scene(dir, 10.0);
  // Another cage: the same scene with the cage's first vertex moved.
  std::string text = slurp(other);
  text.replace(text.find("[[20, 20]"), 9, "[[30, 25]");
  std::ofstream(other) << text;
  const std::string foreign = stored_entry(dir, other, "other");
  const std::string entry = stored_entry(dir, scene, "cache");
  fs::copy_file(foreign, entry, fs::copy_options::overwrite_existing);
  const CommandResult r =
      run("render " + scene + " -v --progress none --cache " + dir.file("cache"), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("coordinate cache mismatch"), std::string::npos) << r.err;
  EXPECT_TRUE(compare_frames(dir, "ref", "out").empty());
}

}  // namespace
}  // namespace morphox
