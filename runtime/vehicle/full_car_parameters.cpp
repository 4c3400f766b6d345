#include "runtime/vehicle/full_car_parameters.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::runtime {

FullCarParameters FullCarParameters::with_front_axle(const VehicleParameters& p) {
  p.validate();
  const std::pair<const char*, std::pair<double, double>> pairs[] = {
      {"l_L/l_R", {p.l_L, p.l_R}},
      {"k_L/k_R", {p.k_L, p.k_R}},
      {"m_uL/m_uR", {p.m_uL, p.m_uR}},
      {"k_tL/k_tR", {p.k_tL, p.k_tR}},
      {"c_tL/c_tR", {p.c_tL, p.c_tR}}};
  for (const auto& [name, values] : pairs) {
    if (values.first != values.second) {
      throw ParameterError(std::string("full car: the front axle must be left-right symmetric; ") +
                           name + " = " + format_number(values.first) + " / " +
                           format_number(values.second));
    }
  }
  FullCarParameters f;
  const double front_share = f.b / f.wheelbase();  // the front axle's share of m_s
  f.m_s = p.m_s / front_share;
  f.I_x = p.I_r / front_share;
  f.l_f = f.l_r = p.l_L;
  f.m_uf = f.m_ur = p.m_uL;
  f.k_f = p.k_L;
  f.k_r = p.k_L * (1.0 - front_share) / front_share;
  f.k_tf = f.k_tr = p.k_tL;
  f.c_tf = f.c_tr = p.c_tL;
  f.D_b = p.D_b;
  f.D_r = p.D_r;
  f.h_r = p.h_r;
  return f;
}

void FullCarParameters::validate() const {
  const auto positive = [](const char* name, double v, const char* unit) {
    require_in_interval<ParameterError>(std::string("full car parameter ") + name, v,
                                        {0.0, 1e9, true}, unit);
  };
  const auto non_negative = [](const char* name, double v, const char* unit) {
    require_in_interval<ParameterError>(std::string("full car parameter ") + name, v, {0.0, 1e13},
                                        unit);
  };
  positive("m_s", m_s, "kg");
  positive("I_x", I_x, "kg m^2");
  positive("I_y", I_y, "kg m^2");
  positive("a", a, "m");
  positive("b", b, "m");
  positive("l_f", l_f, "m");
  positive("l_r", l_r, "m");
  positive("m_uf", m_uf, "kg");
  positive("m_ur", m_ur, "kg");
  non_negative("k_f", k_f, "N/m");
  non_negative("k_r", k_r, "N/m");
  positive("k_tf", k_tf, "N/m");
  positive("k_tr", k_tr, "N/m");
  non_negative("c_tf", c_tf, "N s/m");
  non_negative("c_tr", c_tr, "N s/m");
  positive("D_b", D_b, "m");
  non_negative("h_r", h_r, "m");
  non_negative("h_cg", h_cg, "m");
  non_negative("D_r", D_r, "m");
  if (!(D_r < D_b)) {
    throw ParameterError("full car parameter D_r = " + format_number(D_r) +
                         " must be below D_b = " + format_number(D_b) +
                         " (m): the rod must fit in the bore");
  }
}

double FullCarParameters::lower_area() const { return std::numbers::pi * D_b * D_b / 4.0; }

double FullCarParameters::upper_area() const {
  return std::numbers::pi * (D_b * D_b - D_r * D_r) / 4.0;
}

nlohmann::ordered_json FullCarParameters::to_json() const {
  return {{"m_s", m_s}, {"I_x", I_x},   {"I_y", I_y},   {"a", a},       {"b", b},
          {"l_f", l_f}, {"l_r", l_r},   {"m_uf", m_uf}, {"m_ur", m_ur}, {"k_f", k_f},
          {"k_r", k_r}, {"k_tf", k_tf}, {"k_tr", k_tr}, {"c_tf", c_tf}, {"c_tr", c_tr},
          {"D_b", D_b}, {"D_r", D_r},   {"h_r", h_r},   {"h_cg", h_cg}};
}

}  // namespace hisnet::runtime
