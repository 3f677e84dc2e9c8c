// Fuzz target: the OctoMap loader (loadOctomap, .bt binary and .ot full files).
//
// The input is the file's bytes; a file that starts with the binary magic line is loaded as .bt,
// anything else as .ot, so the corpus holds real OctoMap files. Promise checked: the loader
// returns a valid Scene or throws std::runtime_error naming the file; it never crashes, never
// reads past the data and never allocates without bound (scene_io.h).
#include <cstring>
#include <string>

#include "fuzz_support.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace {

namespace scenes = ompl_kino_ro::scenes;

constexpr char kBinaryMagic[] = "# Octomap OcTree binary file";

bool startsWithBinaryMagic(const std::uint8_t* data, std::size_t size) {
  const std::size_t n = sizeof(kBinaryMagic) - 1;
  return size >= n && std::memcmp(data, kBinaryMagic, n) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static okr_fuzz::ScratchFile bt(".bt"), ot(".ot");
  okr_fuzz::ScratchFile& file = startsWithBinaryMagic(data, size) ? bt : ot;
  const std::string& path = file.write(data, size);
  try {
    const scenes::Scene scene = scenes::loadOctomap(path);
    scenes::validateScene(scene);  // what the loader returns is usable as is
  } catch (const std::exception& e) {
    okr_fuzz::checkLoaderError(e, path);
  }
  return 0;
}
