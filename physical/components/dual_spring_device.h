#pragma once
/// \file
/// Dual-spring device: a free piston of area A_d in a bore between two fluid ports, centred by
/// springs k_1, k_2 (preloaded, so both act over the whole travel), mass m_p, viscous seal
/// friction c_p, travel ±x_max ended by stiff stops (docs/MODEL.md §4 "dual-spring device", §9).
/// Piston position x is positive towards port b; the pressure difference p_a − p_b drives it:
///
///   m_p du/dt = A_d (p_a − p_b) − (k_1 + k_2) x − c_p u + F_stop(x),   dx/dt = u,
///   F_stop = −k_stop (x − x_max) for x > x_max, −k_stop (x + x_max) for x < −x_max, else 0,
///   flow a → b:  Q = A_d u   (equal flow at both ports: a two-terminal compliance).
///
/// Linear element: C = A_d² / (k_1 + k_2) (docs/MODEL.md §4), in series with the parasitic
/// inertance m_p/A_d² and resistance c_p/A_d². Leaving the travel is flagged by the model.
/// Stored energy: ½ (k_1 + k_2) x² + ½ m_p u² + ½ k_stop (|x| − x_max)₊².

#include <string_view>

namespace hisnet::physical {

struct DualSpringDeviceParameters {
  double piston_area = 1.9635e-3;   ///< A_d (m^2), [1e-5, 0.1] (50 mm bore)
  double spring_rate_1 = 5e4;       ///< k_1 (N/m), [1, 1e9]
  double spring_rate_2 = 5e4;       ///< k_2 (N/m), [1, 1e9]
  double piston_mass = 0.3;         ///< m_p (kg), [1e-3, 100]
  double seal_damping = 0.0;        ///< c_p (N s/m), [0, 1e6]
  double travel_limit = 0.03;       ///< x_max (m), [1e-4, 1]
  double end_stop_stiffness = 1e8;  ///< k_stop (N/m), [1e3, 1e12]

  void validate(std::string_view name) const;  ///< throws runtime::ParameterError
};

class DualSpringDevice {
 public:
  explicit DualSpringDevice(const DualSpringDeviceParameters& parameters,
                            std::string_view name = "device");

  const DualSpringDeviceParameters& parameters() const { return parameters_; }
  double spring_rate() const { return k_; }  ///< k_1 + k_2 (N/m)
  /// C = A_d² / (k_1 + k_2) (m^3/Pa).
  double compliance() const;
  /// m_p / A_d² (kg/m^4).
  double piston_inertance() const;

  double end_stop_force(double x) const;
  /// du/dt for p_a − p_b = dp.
  double acceleration(double x, double u, double dp) const;
  double flow(double u) const { return parameters_.piston_area * u; }
  bool within_travel(double x) const;
  double stored_energy(double x, double u) const;

 private:
  DualSpringDeviceParameters parameters_;
  double k_;
};

}  // namespace hisnet::physical
