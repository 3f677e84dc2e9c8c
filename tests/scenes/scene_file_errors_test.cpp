// loadOrGenerateScene / loadSceneFile errors name the file and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/scenes/scene_io.h"

namespace {

using namespace ompl_kino_ro::scenes;
namespace fs = std::filesystem;

std::string messageOf(const std::string& name) {
  try {
    loadOrGenerateScene(name, 1);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneFileErrors, AnUnknownNameListsTheBuiltInScenes) {
  EXPECT_EQ(messageOf("forrest"),
            "unknown scene 'forrest': neither a built-in scene (forest, cave, corridor, walls) nor a scene file "
            "(.json, .bt, .ot, .pcd)");
}

TEST(SceneFileErrors, FilesThatCannotBeOpenedSayWhy) {
  const fs::path d = fs::path(OKR_BINARY_DIR) / "scene_file_errors";
  fs::remove_all(d);
  fs::create_directories(d / "folder.json");
  for (const char* ext : {".json", ".bt", ".ot", ".pcd"}) {
    const std::string p = (d / (std::string("missing") + ext)).string();
    EXPECT_EQ(messageOf(p), p + ": cannot open (no such file)");
  }
  EXPECT_EQ(messageOf((d / "folder.json").string()),
            (d / "folder.json").string() + ": cannot open (a folder, not a file)");
  EXPECT_EQ(messageOf(d.string()), d.string() + ": cannot open (a folder, not a file)");
  Scene s = loadOrGenerateScene("walls", 1);
  try {
    saveSceneJson(s, (d / "no_such_folder" / "s.json").string());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open for writing (no such folder"), std::string::npos) << e.what();
  }
}

}  // namespace
