#include "runtime/load_cases/bicycle_model.h"

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::runtime {

void BicycleModelOptions::validate() const {
  require_in_interval<OptionError>("bicycle.mass", mass, {1.0, 1e5}, "kg");
  require_in_interval<OptionError>("bicycle.yaw_inertia", yaw_inertia, {1.0, 1e6}, "kg m^2");
  require_in_interval<OptionError>("bicycle.front_axle_distance", front_axle_distance,
                                   {0.0, 10.0, true}, "m");
  require_in_interval<OptionError>("bicycle.rear_axle_distance", rear_axle_distance,
                                   {0.0, 10.0, true}, "m");
  require_in_interval<OptionError>("bicycle.front_cornering_stiffness", front_cornering_stiffness,
                                   {0.0, 1e7, true}, "N/rad");
  require_in_interval<OptionError>("bicycle.rear_cornering_stiffness", rear_cornering_stiffness,
                                   {0.0, 1e7, true}, "N/rad");
  require_in_interval<OptionError>("bicycle.speed", speed, {0.0, 100.0, true}, "m/s");
}

BicycleModel::BicycleModel(const BicycleModelOptions& options) : options_(options) {
  options_.validate();
  const double m = options_.mass, Iz = options_.yaw_inertia, a = options_.front_axle_distance,
               b = options_.rear_axle_distance, Cf = options_.front_cornering_stiffness,
               Cr = options_.rear_cornering_stiffness, U = options_.speed;
  // v_y' = (F_yf + F_yr)/m - U r,  r' = (a F_yf - b F_yr)/I_z.
  A_ << -(Cf + Cr) / (m * U), (b * Cr - a * Cf) / (m * U) - U,  //
      (b * Cr - a * Cf) / (Iz * U), -(a * a * Cf + b * b * Cr) / (Iz * U);
  B_ << Cf / m, a * Cf / Iz;
  // a_y = v_y' + U r.
  C_ay_ << A_(0, 0), A_(0, 1) + U;
  D_ay_ = B_(0);
}

double BicycleModel::understeer_gradient() const {
  const double L = options_.front_axle_distance + options_.rear_axle_distance;
  return options_.mass / L *
         (options_.rear_axle_distance / options_.front_cornering_stiffness -
          options_.front_axle_distance / options_.rear_cornering_stiffness);
}

double BicycleModel::steady_state_gain() const {
  return -(C_ay_ * A_.partialPivLu().solve(B_))(0) + D_ay_;
}

double BicycleModel::lateral_acceleration(const Eigen::Vector2d& x, double delta) const {
  return C_ay_ * x + D_ay_ * delta;
}

}  // namespace hisnet::runtime
