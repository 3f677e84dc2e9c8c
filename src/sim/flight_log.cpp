#include "ompl_kino_ro/sim/flight_log.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace ompl_kino_ro::sim {

void writeFlightLogCsv(const std::vector<FlightSample>& log, const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write the flight log '" + path + "'");
  std::fprintf(
      f.get(),
      "t_s,x_m,y_m,z_m,x_ref_m,y_ref_m,z_ref_m,vx_mps,vy_mps,vz_mps,vx_ref_mps,vy_ref_mps,vz_ref_mps,"
      "roll_rad,pitch_rad,yaw_rad,yaw_ref_rad,tilt_deg,rpm1,rpm2,rpm3,rpm4,tracking_error_m,saturated,heading_rad\n");
  for (const FlightSample& s : log) {
    std::fprintf(f.get(),
                 "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f,%.4f,%.1f,"
                 "%.1f,%.1f,%.1f,%.6f,%d,%.6f\n",
                 s.t_s, s.position.x(), s.position.y(), s.position.z(), s.position_ref.x(), s.position_ref.y(),
                 s.position_ref.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(), s.velocity_ref.x(),
                 s.velocity_ref.y(), s.velocity_ref.z(), s.rpy_rad.x(), s.rpy_rad.y(), s.rpy_rad.z(), s.yaw_ref_rad,
                 s.tilt_deg, s.motor_rpm[0], s.motor_rpm[1], s.motor_rpm[2], s.motor_rpm[3], s.tracking_error_m,
                 s.saturated ? 1 : 0, s.heading_rad);
  }
  if (std::ferror(f.get())) throw std::runtime_error("error while writing the flight log '" + path + "'");
}

}  // namespace ompl_kino_ro::sim
