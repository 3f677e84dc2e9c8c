// A separate project that links the installed ompl_kino_ro package.
#include <cmath>
#include <iostream>
#include <memory>

#include <ompl_kino_ro/dynamics/bvp_steer.h>
#include <ompl_kino_ro/optimization/base3_bspline.h>

int main() {
  using namespace ompl_kino_ro;
  using namespace ompl_kino_ro::dynamics;
  const KinoState a = KinoState::atRest({0, 0, 0});
  const KinoState b = KinoState::atRest({10, 0, 0});
  const SteerResult r = steer(a, b);
  if (!r.ok() || !(r.duration > 0) || (r.segment.position(r.duration) - b.p).norm() > 1e-9) {
    std::cout << "consumer: steer failed\n";
    return 1;
  }
  // Base 3 runs NLopt inside the library (a private dependency): a consumer needs no NLopt itself.
  world::Bounds bounds;
  bounds.min = Eigen::Vector3d(-1, -3, -1);
  bounds.max = Eigen::Vector3d(11, 3, 1);
  const auto w = std::make_shared<const world::World>(bounds, std::vector<world::Obstacle>{});
  const optimization::Base3Refiner base3(w, {}, 50.0);
  const optimization::RefineResult refined = base3.refine(core::PiecewiseTrajectory({r.segment}));
  if (!refined.success || refined.iterations < 1) {
    std::cout << "consumer: Base 3 failed (" << optimization::toString(refined.status) << ")\n";
    return 1;
  }
  std::cout << "consumer: ok (tau* = " << r.duration << " s, Base 3 " << refined.iterations << " evaluations)\n";
  return 0;
}
