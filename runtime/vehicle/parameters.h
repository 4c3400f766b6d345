#pragma once
/// \file
/// Vehicle and HIS parameters (docs/MODEL.md §6.1, §6.2). Names, units, defaults and ranges come
/// from specs/parameters.json, embedded in the library at build time.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "runtime/errors.h"

namespace hisnet::runtime {

/// One entry of specs/parameters.json.
struct ParameterSpec {
  std::string name;
  std::string unit;
  std::string description;
  double default_value;
  double min;
  double max;
};

/// All parameter specs in file order (parsed once from the embedded JSON).
const std::vector<ParameterSpec>& parameter_specs();

/// The 4-DOF half-car and HIS parameters in SI units. Sign conventions: docs/MODEL.md §1.
/// A default-constructed object holds NaN everywhere; start from defaults().
struct VehicleParameters {
  double m_s;   ///< sprung mass (kg)
  double I_r;   ///< roll inertia (kg m^2)
  double m_uL;  ///< left unsprung mass (kg)
  double m_uR;  ///< right unsprung mass (kg)
  double l_L;   ///< CG to left strut (m)
  double l_R;   ///< CG to right strut (m)
  double k_L;   ///< left coil spring (N/m)
  double k_R;   ///< right coil spring (N/m)
  double k_tL;  ///< left tyre stiffness (N/m)
  double k_tR;  ///< right tyre stiffness (N/m)
  double c_tL;  ///< left tyre damping (N s/m)
  double c_tR;  ///< right tyre damping (N s/m)
  double h_r;   ///< CG height above the roll axis (m)
  double D_b;   ///< bore diameter (m)
  double D_r;   ///< rod diameter (m)
  double R_u;   ///< upper-chamber valve resistance (Pa s/m^3)
  double R_l;   ///< lower-chamber valve resistance (Pa s/m^3)
  double R_a;   ///< benchmark accumulator-inlet resistance (Pa s/m^3)
  double C_A;   ///< accumulator compliance (m^3/Pa)

  VehicleParameters();

  /// The defaults of specs/parameters.json.
  static VehicleParameters defaults();

  /// defaults() overridden by a JSON object {"name": number, ...}; a "comment" string is ignored.
  /// source_name (e.g. a file name) prefixes every error message.
  static VehicleParameters from_json(const nlohmann::json& overrides, std::string_view source_name);

  /// Overrides the named entries of this object, then validate()s the result.
  void apply_json(const nlohmann::json& overrides, std::string_view source_name);

  /// Sets one parameter after checking its name and range (cross-checks: validate()).
  void set(std::string_view name, double value);
  /// Value of one parameter; unknown names throw ParameterError.
  double get(std::string_view name) const;

  /// Every parameter range, and D_r < D_b. Throws ParameterError.
  void validate() const;

  /// All values as {"name": value} in file order.
  nlohmann::json to_json() const;

  /// Parameter names in file order.
  static std::vector<std::string> names();
  /// Spec of one parameter; unknown names throw ParameterError listing the allowed ones.
  static const ParameterSpec& spec(std::string_view name);
  static const std::string& unit(std::string_view name);
  static const std::string& description(std::string_view name);

  /// Lower (full-bore) chamber area A_l = pi D_b^2 / 4 (docs/MODEL.md §3.1).
  double lower_area() const;
  /// Upper (annulus) chamber area A_u = pi (D_b^2 - D_r^2) / 4 (docs/MODEL.md §3.1).
  double upper_area() const;
};

}  // namespace hisnet::runtime
