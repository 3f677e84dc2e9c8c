// Fuzz target: the PCD point-cloud loader (loadPcd, DATA ascii and binary), default options.
//
// The input is the file's bytes. Promise checked: the loader returns a valid Scene or throws
// std::runtime_error naming the file; it never crashes, never reads past the data and never
// allocates without bound (scene_io.h).
#include <string>

#include "fuzz_support.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace scenes = ompl_kino_ro::scenes;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static okr_fuzz::ScratchFile file(".pcd");
  const std::string& path = file.write(data, size);
  try {
    const scenes::Scene scene = scenes::loadPcd(path);
    scenes::validateScene(scene);  // what the loader returns is usable as is
  } catch (const std::exception& e) {
    okr_fuzz::checkLoaderError(e, path);
  }
  return 0;
}
