#include "cli/load_case_flags.h"

namespace hisnet::cli {

void add_load_case_options(CLI::App* cmd, LoadCaseFlags& f, OptionNames& names, CostNormFlag norm) {
  auto& b = f.cost.bump;
  auto& h = f.cost.fishhook;
  const auto add = [&](const std::string& option, const std::string& field, double& value,
                       const std::string& help) {
    add_field_option(cmd, names, option, field, value, help);
  };
  add("--bump-height", "bump.height", b.height, "bump height h_b (m)");
  add("--bump-length", "bump.length", b.length, "bump length L_b (m)");
  add("--bump-speed", "bump.speed", b.speed, "vehicle speed over the bump (m/s)");
  cmd->add_option("--bump-wheel", f.wheel, "wheel that crosses the bump")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  add("--bump-start", "bump.start_time", b.start_time, "time the wheel reaches the bump (s)");
  add("--bump-duration", "bump.duration", b.duration, "bump simulation window (s)");
  add("--fishhook-scalar", "fishhook.steering_scalar", h.steering_scalar,
      "NHTSA steering scalar SS (amplitude = SS x delta_0.3g)");
  add("--fishhook-dwell", "fishhook.dwell", h.dwell, "dwell at the first steer (s)");
  add("--fishhook-hold", "fishhook.hold", h.hold, "hold at the counter-steer (s)");
  add("--fishhook-rate", "fishhook.steering_rate", h.steering_rate, "handwheel rate (deg/s)");
  add("--fishhook-speed", "bicycle.speed", h.vehicle.speed, "manoeuvre speed (m/s)");
  add("--fishhook-limit", "fishhook.acceleration_limit_g", h.acceleration_limit_g,
      "lateral acceleration limit (g, tyre saturation)");
  add("--fishhook-steering-ratio", "fishhook.steering_ratio", h.steering_ratio,
      "handwheel / road-wheel angle");
  add("--fishhook-start", "fishhook.start_time", h.start_time, "time the steering starts (s)");
  add("--fishhook-duration", "fishhook.duration", h.duration, "fishhook simulation window (s)");
  add("--step", "cost.step", f.cost.step, "simulation step h (s)");
  if (norm == CostNormFlag::kWith) {
    cmd->add_option("--cost", f.norm,
                    "J = the peak or the RMS of the ride objective's output over the bump "
                    "(F_R by default; on the road J is the RMS)")
        ->check(CLI::IsMember({"peak", "rms"}))
        ->capture_default_str();
  }
}

runtime::CostOptions load_case_options(const LoadCaseFlags& f) {
  runtime::CostOptions c = f.cost;
  c.bump.wheel = f.wheel == "left" ? runtime::Wheel::kLeft : runtime::Wheel::kRight;
  c.norm = f.norm == "rms" ? runtime::CostNorm::kRms : runtime::CostNorm::kPeak;
  return c;
}

}  // namespace hisnet::cli
