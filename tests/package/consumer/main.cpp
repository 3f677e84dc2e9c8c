// A separate project that links the installed ompl_kino_ro package.
#include <cmath>
#include <iostream>

#include <ompl_kino_ro/dynamics/bvp_steer.h>

int main() {
  using namespace ompl_kino_ro::dynamics;
  const KinoState a = KinoState::atRest({0, 0, 0});
  const KinoState b = KinoState::atRest({10, 0, 0});
  const SteerResult r = steer(a, b);
  if (!r.ok() || !(r.duration > 0) || (r.segment.position(r.duration) - b.p).norm() > 1e-9) {
    std::cout << "consumer: steer failed\n";
    return 1;
  }
  std::cout << "consumer: ok (tau* = " << r.duration << " s)\n";
  return 0;
}
