#include "ompl_kino_ro/sim/yaw_profile.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_kino_ro::sim {

YawProfile::YawProfile(std::vector<YawSegment> segments) : segments_(std::move(segments)) {
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const YawSegment& s = segments_[i];
    bool finite = std::isfinite(s.duration_s) && s.duration_s > 0.0;
    for (double c : s.yaw_rad.coefficients()) finite = finite && std::isfinite(c);
    if (!finite) {
      std::ostringstream os;
      os << "yaw profile piece " << i << " has a non-finite coefficient or a non-positive duration (" << s.duration_s
         << " s)";
      throw std::invalid_argument(os.str());
    }
  }
}

double YawProfile::duration() const {
  double T = 0.0;
  for (const YawSegment& s : segments_) T += s.duration_s;
  return T;
}

YawSample YawProfile::at(double t) const {
  if (segments_.empty()) throw std::logic_error("YawProfile::at on an empty profile");
  YawSample out;
  if (!(t > 0.0)) {
    out.yaw_rad = segments_.front().yaw_rad(0.0);
    return out;
  }
  for (const YawSegment& s : segments_) {
    if (t <= s.duration_s) {
      const core::Polynomial rate = s.yaw_rad.derivative();
      out.yaw_rad = s.yaw_rad(t);
      out.rate_radps = rate(t);
      out.acceleration_radps2 = rate.derivative()(t);
      return out;
    }
    t -= s.duration_s;
  }
  out.yaw_rad = segments_.back().yaw_rad(segments_.back().duration_s);  // after the end: hold, at rest
  return out;
}

}  // namespace ompl_kino_ro::sim
