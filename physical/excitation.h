#pragma once
/// \file
/// Load cases as continuous-time inputs of the physical model (the same runtime load cases as
/// the linear stage: docs/MODEL.md §5): road displacements and rates under each tyre and the roll
/// moment M_x, evaluated at any t, with the times where the right-hand side is discontinuous
/// (integration restarts there).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/input_history.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::physical {

struct ExcitationSample {
  double z_rL = 0.0, z_rR = 0.0;    ///< road under each tyre (m)
  double dz_rL = 0.0, dz_rR = 0.0;  ///< their rates (m/s)
  double M_x = 0.0;                 ///< roll moment (N m), same sign as theta
};

class Excitation {
 public:
  virtual ~Excitation() = default;
  virtual std::string name() const = 0;
  /// Window [0, duration] (s).
  virtual double duration() const = 0;
  /// Time after which the input is identically zero (duration() when it never stops).
  virtual double end_time() const = 0;
  /// Inputs at t; left_sided selects the rates' left limits at a discontinuity.
  virtual ExcitationSample at(double t, bool left_sided) const = 0;
  /// Sorted times in (0, duration) where a rate jumps or a corner lies.
  virtual std::vector<double> breakpoints() const = 0;
};

class BumpExcitation final : public Excitation {
 public:
  explicit BumpExcitation(const runtime::BumpOptions& options = {});
  std::string name() const override { return "bump"; }
  double duration() const override { return bump_.options().duration; }
  double end_time() const override { return bump_.end_time(); }
  ExcitationSample at(double t, bool left_sided) const override;
  std::vector<double> breakpoints() const override;
  const runtime::Bump& bump() const { return bump_; }

 private:
  runtime::Bump bump_;
};

/// An input given by samples u_k, u'_k at t_k = k h (runtime::InputHistory, rows z_rL, z_rR,
/// M_x), interpolated by the same cubic Hermite hold the linear stage uses
/// (runtime::HoldOrder::kCubicHermite): C¹ between samples, O(h⁴) for smooth inputs. Rates are
/// the derivative of the interpolant. Evaluating it costs a few multiplications, where the
/// fishhook's exact bicycle state needs a matrix exponential and the rough road hundreds of
/// cosines.
class SampledExcitation : public Excitation {
 public:
  SampledExcitation(std::string name, const runtime::InputHistory& history, double end_time);
  std::string name() const override { return name_; }
  double duration() const override { return duration_; }
  double end_time() const override { return end_time_; }
  ExcitationSample at(double t, bool left_sided) const override;
  std::vector<double> breakpoints() const override { return {}; }

 private:
  std::string name_;
  double step_;
  double duration_;
  double end_time_;
  Eigen::Index intervals_;
  std::vector<double> coefficients_;  // [interval][input][4]
};

class FishhookExcitation final : public SampledExcitation {
 public:
  /// M_x = m_s h_r a_y(t) with the vehicle's m_s and h_r, sampled every `step` seconds.
  FishhookExcitation(const runtime::VehicleParameters& vehicle,
                     const runtime::FishhookOptions& options = {}, double step = 1e-3);
};

/// The ISO 8608 road of runtime::RoughRoad, faded in over the first `fade_in` seconds by a
/// raised cosine w(t) (z = w z_road, z' = w z_road' + w' z_road): the profile does not start
/// at 0, and a vehicle at rest on a step of several centimetres would lift a tyre at t = 0.
class RoughRoadExcitation final : public SampledExcitation {
 public:
  explicit RoughRoadExcitation(const runtime::RoughRoadOptions& options = {}, double step = 1e-3,
                               double fade_in = 1.0);
};

}  // namespace hisnet::physical
