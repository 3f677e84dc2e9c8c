#pragma once
// Shared pieces of the fuzz harnesses (tests/fuzz/fuzz_*.cpp): the contract checks that turn a
// broken promise into an abort (which libFuzzer and the replay driver report as a failure), and
// a scratch file for the loaders that read from a path.
//
// Each harness defines LLVMFuzzerTestOneInput. It is linked either with libFuzzer (OKR_FUZZ=ON,
// clang) or with replay_main.cpp, which feeds it the committed corpus and regression inputs in
// every normal and sanitizer build.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>

namespace okr_fuzz {

/// Aborts with a message: a broken contract is a finding, like a crash.
[[noreturn]] inline void violation(const std::string& what) {
  std::fprintf(stderr, "fuzz contract violated: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) violation(what);
}

/// The documented error of every scene loader (scene_io.h): a std::runtime_error whose message
/// starts with the file name (or the JSON origin). Anything else escaping a loader is a finding.
inline void checkLoaderError(const std::exception& e, const std::string& origin) {
  if (dynamic_cast<const std::runtime_error*>(&e) == nullptr)
    violation(std::string("loader threw a non-runtime_error: ") + e.what());
  if (std::string(e.what()).rfind(origin, 0) != 0)
    violation("loader error does not start with '" + origin + "': " + e.what());
}

/// A per-process scratch file that holds the current input, for the loaders that take a path;
/// removed at exit. In $TMPDIR if set, else in /dev/shm (memory: several times faster per input
/// than a disk-backed /tmp) if it exists, else in /tmp.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& extension) {
    const char* env = std::getenv("TMPDIR");
    const std::string dir = env && *env ? env : (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    path_ = dir + "/okr_fuzz_" + std::to_string(getpid()) + extension;
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    f.close();
    check(static_cast<bool>(f), "cannot write the scratch file " + path_);
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace okr_fuzz
