#include <cstddef>

#include <Eigen/LU>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/half_car_port_model.h"
#include "runtime/vehicle/his_geometry.h"
#include "runtime/vehicle/port_geometry.h"
#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {

Eigen::MatrixXcd half_car_port_frequency_response(const VehicleParameters& p,
                                                  const std::vector<PortOperator>& pipelines,
                                                  std::complex<double> s) {
  p.validate();
  for (std::size_t X = 0; X < pipelines.size(); ++X) {
    validate_port_operator(pipelines[X], pipeline_label(X));
  }
  check_chamber_coverage(pipelines);
  const HisGeometry g = his_geometry(p);
  using Matrix4c = Eigen::Matrix4cd;
  const Eigen::Matrix<std::complex<double>, 2, 4> T = g.T.cast<std::complex<double>>();
  // Dynamic stiffness of the struts: K_s T + sum_X A_e,X H_X(s) U_X^T (2 x 4).
  Eigen::Matrix<std::complex<double>, 2, 4> strut = g.K_s.cast<std::complex<double>>() * T;
  for (const PortOperator& h : pipelines) {
    const Eigen::MatrixXcd Ae = port_area_map(h, g).cast<std::complex<double>>();
    strut += Ae * evaluate_port_operator(h, s) * Ae.transpose() * T;
  }
  const std::complex<double> kt[2] = {p.k_tL + p.c_tL * s, p.k_tR + p.c_tR * s};
  Matrix4c Z = T.transpose() * strut;
  Z.diagonal() += Eigen::Vector4cd(p.m_s * s * s, p.I_r * s * s, p.m_uL * s * s + kt[0],
                                   p.m_uR * s * s + kt[1]);
  Eigen::Matrix<std::complex<double>, 4, 3> rhs = Eigen::Matrix<std::complex<double>, 4, 3>::Zero();
  rhs(2, 0) = kt[0];
  rhs(3, 1) = kt[1];
  rhs(1, 2) = 1.0;
  const Eigen::Matrix<std::complex<double>, 4, 3> q = Z.partialPivLu().solve(rhs);
  Eigen::MatrixXcd H(9, 3);
  H.row(half_car::kZs) = q.row(0);
  H.row(half_car::kTheta) = q.row(1);
  H.row(half_car::kZddS) = s * s * q.row(0);
  H.middleRows<2>(half_car::kDeltaL) = T * q;
  H.middleRows<2>(half_car::kFL) = strut * q;
  for (int w = 0; w < 2; ++w) {
    Eigen::RowVector3cd road = Eigen::RowVector3cd::Zero();
    road(w) = 1.0;
    H.row(half_car::kFtL + w) = kt[w] * (road - q.row(2 + w));
  }
  return H;
}

}  // namespace hisnet::runtime
