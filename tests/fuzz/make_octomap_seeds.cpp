// Writes the OctoMap seed files of the fuzz corpus (tests/fuzz/corpus/octomap/) with liboctomap
// itself, so that the seeds are real .bt/.ot files: `fuzz_make_octomap_seeds DIR` (fuzz build).
#include <octomap/OcTree.h>

#include <cstdio>
#include <string>

namespace {

/// A few occupied cells, a free ray and a pruned 2 x 2 x 2 block: inner nodes, free, occupied
/// and pruned leaves, at 0.1 m.
octomap::OcTree smallTree() {
  constexpr double kResolution_m = 0.1;
  octomap::OcTree tree(kResolution_m);
  for (int i = 0; i < 5; ++i) tree.updateNode(octomap::point3d(0.1f * i, 0.2f, 0.3f), true);
  tree.insertRay(octomap::point3d(-0.5f, -0.5f, 0.0f), octomap::point3d(0.4f, 0.1f, 0.2f));
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      for (int dz = 0; dz < 2; ++dz)
        for (int n = 0; n < 4; ++n)  // several hits: the block saturates and prunes
          tree.updateNode(octomap::point3d(0.8f + 0.1f * dx, 0.8f + 0.1f * dy, 0.8f + 0.1f * dz), true);
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const octomap::OcTree tree = smallTree();
  const bool ok = tree.writeBinaryConst(dir + "/small.bt") && tree.write(dir + "/small.ot");
  std::printf("%s: %zu nodes -> %s/small.bt, %s/small.ot\n", ok ? "ok" : "failed", tree.size(), dir.c_str(),
              dir.c_str());
  return ok ? 0 : 1;
}
