#include "core/temp_registry.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "morphox/files.h"

namespace morphox {
namespace {

struct Registry {
  std::mutex mutex;
  std::set<std::string> files;
  std::set<pid_t> writers;
};

// Never destroyed: a watchdog may use it while the process's static objects are destroyed.
Registry& registry() {
  static Registry* const r = new Registry;
  return *r;
}

// A writer that took a name before the lock may create its file just after the first pass:
// the second one, this much later, removes it.
constexpr std::chrono::milliseconds kSecondPass{20};

void own_register_file(const std::string& path) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.files.insert(path);
}

void own_unregister_file(const std::string& path) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.files.erase(path);
}

void own_register_writer(pid_t child) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.writers.insert(child);
}

void own_unregister_writer(pid_t child) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.writers.erase(child);
}

// Set once, when the image module is loaded, before it writes anything.
std::atomic<const TempRegistryHooks*> g_forward{nullptr};

}  // namespace

void register_temp_file(const std::string& path) {
  const TempRegistryHooks* f = g_forward.load();
  f ? f->register_file(path) : own_register_file(path);
}

void unregister_temp_file(const std::string& path) {
  const TempRegistryHooks* f = g_forward.load();
  f ? f->unregister_file(path) : own_unregister_file(path);
}

void register_temp_writer(pid_t child) {
  const TempRegistryHooks* f = g_forward.load();
  f ? f->register_writer(child) : own_register_writer(child);
}

void unregister_temp_writer(pid_t child) {
  const TempRegistryHooks* f = g_forward.load();
  f ? f->unregister_writer(child) : own_unregister_writer(child);
}

TempRegistryHooks temp_registry_hooks() {
  return {own_register_file, own_unregister_file, own_register_writer, own_unregister_writer};
}

void forward_temp_registry(const TempRegistryHooks& hooks) {
  static TempRegistryHooks forwarded;  // never destroyed before the module's last write
  forwarded = hooks;
  g_forward.store(&forwarded);
}

std::size_t registered_temp_files() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  return r.files.size();
}

std::size_t abandon_temp_files() {
  Registry& r = registry();
  // Never unlocked: a thread about to take a new temp name (or to rename one) waits here until
  // the process ends.
  r.mutex.lock();
  for (const pid_t child : r.writers) ::kill(child, SIGKILL);
  std::size_t removed = 0;
  for (const std::string& path : r.files) removed += ::unlink(path.c_str()) == 0 ? 1 : 0;
  std::this_thread::sleep_for(kSecondPass);
  for (const std::string& path : r.files) removed += ::unlink(path.c_str()) == 0 ? 1 : 0;
  return removed;
}

}  // namespace morphox
