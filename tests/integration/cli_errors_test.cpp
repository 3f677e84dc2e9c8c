// Errors name what to fix: an unknown scene lists the valid ones, a file error names the file and
// the problem (no such file, a folder, no such output folder).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using okr_test::CliRun;
using okr_test::run;
using okr_test::tempDir;

void expectError(const std::string& args, const std::string& message) {
  const CliRun r = run(args);
  EXPECT_EQ(r.status, 2) << args << ": " << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << ":\n" << r.output;
}

TEST(CliErrors, AnUnknownSceneListsTheBuiltInOnes) {
  const fs::path d = tempDir("cli_errors_scene");
  const std::string valid =
      "unknown scene 'forrest': neither a built-in scene (forest, cave, corridor, walls) nor a "
      "scene file (.json, .bt, .ot, .pcd)";
  expectError("plan --scene forrest --out " + d.string(), valid);
  expectError("fly --scene forrest --out " + d.string(), valid);
  expectError("refine --scene forrest --trajectory x.json --out " + d.string(), valid);
  expectError("scene --type forrest --out " + (d / "s.json").string(),
              "unknown scene type 'forrest' (forest, cave, corridor or walls)");
}

TEST(CliErrors, FileErrorsNameTheFileAndTheProblem) {
  const fs::path d = tempDir("cli_errors_files");
  const std::string missing = (d / "missing.json").string();
  expectError("plan --scene " + missing + " --out " + d.string(), missing + ": cannot open (no such file)");
  expectError("plan --scene " + (d / "missing.bt").string() + " --out " + d.string(),
              "missing.bt: cannot open (no such file)");
  expectError("scene --from " + (d / "missing.pcd").string() + " --out " + (d / "s.json").string(),
              "missing.pcd: cannot open (no such file)");
  expectError("plan --scene " + d.string() + " --out " + d.string(),
              d.string() + ": cannot open (a folder, not a file)");
  expectError("refine --scene walls --trajectory " + missing + " --out " + d.string(),
              "trajectory file " + missing + ": cannot open (no such file)");
  expectError("fly --trajectory " + d.string() + " --out " + d.string(),
              "trajectory file " + d.string() + ": cannot open (a folder, not a file)");
  expectError("scene --type walls --out " + (d / "no" / "such" / "s.json").string(),
              "s.json: cannot open for writing (no such folder '" + (d / "no" / "such").string() + "')");
  std::ofstream(d / "a_file") << "x";
  expectError("plan --scene walls --time 0.1 --out " + (d / "a_file" / "out").string(),
              "cannot create the output folder");
  std::ofstream(d / "scene.txt") << "x";
  expectError("plan --scene " + (d / "scene.txt").string() + " --out " + d.string(),
              "unsupported scene file extension '.txt' (expected .json, .bt, .ot or .pcd)");
}

}  // namespace
