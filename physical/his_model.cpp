#include "physical/his_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physical/components/fluid_volume.h"
#include "runtime/errors.h"

namespace hisnet::physical {
namespace {

constexpr int kMaxNodes = 64;
// Mechanical states q = [z_s, theta, z_uL, z_uR] and their rates.
constexpr int kMech = 8;
// Per-pipeline block: dp_c1, dp_c2, Q_c1, Q_c2, dp_N, dV_L, then junctions, then part states.
constexpr int kDp1 = 0, kQ1 = 2, kDpN = 4, kVL = 5, kFirstJunction = 6;

const PhysicalParameters& validated(const PhysicalParameters& p,
                                    const runtime::VehicleParameters& v,
                                    const BranchDesign& branch) {
  v.validate();
  p.validate();
  branch.validate();
  return p;
}

CylinderParameters cylinder_parameters(const runtime::VehicleParameters& v,
                                       const PhysicalParameters& p) {
  return CylinderParameters{v.D_b, v.D_r, p.cylinder_stroke, p.chamber_dead_volume};
}

}  // namespace

PhysicalHisModel::PhysicalHisModel(const runtime::VehicleParameters& vehicle,
                                   const PhysicalParameters& params, const BranchDesign& branch)
    : vehicle_(vehicle),
      params_(validated(params, vehicle, branch)),
      branch_(branch),
      loads_(static_loads(vehicle, params)),
      fluid_law_(params.fluid.bulk_modulus, params.fluid.entrained_air_fraction,
                 params.system_pressure),
      cylinder_(cylinder_parameters(vehicle, params), "cylinder"),
      accumulator_(params.accumulator, params.fluid, params.system_pressure, "accumulator"),
      leg_(params.leg_pipe, params.fluid, "leg_pipe"),
      valve_u_(params.orifice(params.upper_valve_diameter), params.fluid, "upper_valve"),
      valve_l_(params.orifice(params.lower_valve_diameter), params.fluid, "lower_valve"),
      circuit_(layout_circuit(branch.network)) {
  if (circuit_.num_nodes > kMaxNodes)
    throw runtime::ModelError("accumulator branch '" + branch.network.to_string() + "' has " +
                              std::to_string(circuit_.num_nodes) + " nodes; at most " +
                              std::to_string(kMaxNodes) + " are supported");
  // Pipeline A: chamber 1 = left upper, chamber 2 = right lower; B: left lower, right upper.
  chambers_[0] = {Chamber{0, true}, Chamber{1, false}};
  chambers_[1] = {Chamber{0, false}, Chamber{1, true}};

  node_volume_.assign(static_cast<std::size_t>(circuit_.num_nodes), params.junction_volume);
  node_volume_[0] = params.node_volume + 2.0 * leg_.volume();
  node_volume_[1] = 0.0;
  int state = kFirstJunction + (circuit_.num_nodes - 2);
  std::vector<std::string> part_states;
  for (const auto& e : circuit_.edges) {
    const BranchPart& part = branch.parts.at(e.element);
    Edge edge{part.kind, e.a, e.b, -1, -1};
    double side_volume_a = 0.0, side_volume_b = 0.0;
    switch (part.kind) {
      case PartKind::kOrifice:
        edge.part = static_cast<int>(orifices_.size());
        orifices_.emplace_back(part.orifice, params.fluid, e.element);
        orifice_names_.push_back(e.element);
        break;
      case PartKind::kPipe: {
        edge.part = static_cast<int>(pipes_.size());
        pipes_.emplace_back(part.pipe, params.fluid, e.element);
        pipe_names_.push_back(e.element);
        edge.state = state++;
        part_states.push_back(e.element + ".Q");
        side_volume_a = side_volume_b = 0.5 * pipes_.back().volume();
        break;
      }
      case PartKind::kDualSpringDevice:
        edge.part = static_cast<int>(devices_.size());
        devices_.emplace_back(part.device, e.element);
        device_names_.push_back(e.element);
        edge.state = state;
        state += 2;
        part_states.push_back(e.element + ".x");
        part_states.push_back(e.element + ".u");
        side_volume_a = side_volume_b = part.device.piston_area * part.device.travel_limit;
        break;
    }
    if (e.a != 1) node_volume_[static_cast<std::size_t>(e.a)] += side_volume_a;
    if (e.b != 1) node_volume_[static_cast<std::size_t>(e.b)] += side_volume_b;
    edges_.push_back(edge);
  }
  block_size_ = state;
  block_ = {kMech, kMech + block_size_};
  num_states_ = kMech + 2 * block_size_;

  state_names_ = {"z_s", "theta", "z_uL", "z_uR", "v_z_s", "v_theta", "v_z_uL", "v_z_uR"};
  nominal_ = {1e-2, 1e-2, 1e-2, 1e-2, 0.1, 0.1, 0.1, 0.1};
  const std::array<std::array<const char*, 2>, 2> chamber_names{{{"Lu", "Rl"}, {"Ll", "Ru"}}};
  for (int x = 0; x < 2; ++x) {
    const std::string X = x == 0 ? "A." : "B.";
    for (int c = 0; c < 2; ++c) state_names_.push_back(X + "dp_" + chamber_names[x][c]);
    for (int c = 0; c < 2; ++c) state_names_.push_back(X + "Q_" + chamber_names[x][c]);
    state_names_.push_back(X + "dp_N");
    state_names_.push_back(X + "dV_L");
    nominal_.insert(nominal_.end(), {1e5, 1e5, 1e-4, 1e-4, 1e5, 1e-5});
    for (int j = 2; j < circuit_.num_nodes; ++j) {
      state_names_.push_back(X + "dp_J" + std::to_string(j - 1));
      nominal_.push_back(1e5);
    }
    for (const auto& s : part_states) {
      state_names_.push_back(X + s);
      const char last = s.back();
      nominal_.push_back(last == 'Q' ? 1e-4 : last == 'x' ? 1e-3 : 1e-2);
    }
  }
}

const Orifice& PhysicalHisModel::branch_orifice(const std::string& element) const {
  for (std::size_t i = 0; i < orifice_names_.size(); ++i)
    if (orifice_names_[i] == element) return orifices_[i];
  throw runtime::ModelError("the branch has no orifice '" + element + "'");
}
const Pipe& PhysicalHisModel::branch_pipe(const std::string& element) const {
  for (std::size_t i = 0; i < pipe_names_.size(); ++i)
    if (pipe_names_[i] == element) return pipes_[i];
  throw runtime::ModelError("the branch has no pipe '" + element + "'");
}
const DualSpringDevice& PhysicalHisModel::branch_device(const std::string& element) const {
  for (std::size_t i = 0; i < device_names_.size(); ++i)
    if (device_names_[i] == element) return devices_[i];
  throw runtime::ModelError("the branch has no dual-spring device '" + element + "'");
}

double PhysicalHisModel::tyre_spring_damper_force(int side, const double* y,
                                                  const ExcitationSample& in) const {
  const auto& v = vehicle_;
  return side == 0 ? v.k_tL * (in.z_rL - y[2]) + v.c_tL * (in.dz_rL - y[6])
                   : v.k_tR * (in.z_rR - y[3]) + v.c_tR * (in.dz_rR - y[7]);
}

double PhysicalHisModel::tyre_force(int side, const double* y, const ExcitationSample& in) const {
  const double static_load = side == 0 ? loads_.tyre_load_L : loads_.tyre_load_R;
  return std::max(-static_load, tyre_spring_damper_force(side, y, in));
}

double PhysicalHisModel::valve_pressure_drop(bool upper, double Q) const {
  if (params_.valve_model == ValveModel::kLinear) return (upper ? vehicle_.R_u : vehicle_.R_l) * Q;
  return (upper ? valve_u_ : valve_l_).pressure_drop(Q);
}

void PhysicalHisModel::node_pressures(int x, const double* y, double* p) const {
  const double* blk = y + block_[static_cast<std::size_t>(x)];
  p[0] = blk[kDpN];
  p[1] = accumulator_.pressure(accumulator_.static_liquid_volume() + blk[kVL]) -
         params_.system_pressure;
  for (int j = 2; j < circuit_.num_nodes; ++j) p[j] = blk[kFirstJunction + j - 2];
}

double PhysicalHisModel::edge_flow(const Edge& e, const double* blk, const double* p) const {
  switch (e.kind) {
    case PartKind::kOrifice:
      return orifices_[static_cast<std::size_t>(e.part)].flow(p[e.a] - p[e.b]);
    case PartKind::kPipe:
      return blk[e.state];
    case PartKind::kDualSpringDevice:
      return devices_[static_cast<std::size_t>(e.part)].flow(blk[e.state + 1]);
  }
  return 0.0;
}

int PhysicalHisModel::derivatives(const double* y, const ExcitationSample& in, double* dy) const {
  const auto& v = vehicle_;
  const double l_L = v.l_L, l_R = v.l_R;
  const double d[2] = {y[2] - y[0] - l_L * y[1], y[3] - y[0] + l_R * y[1]};
  const double vel[2] = {y[6] - y[4] - l_L * y[5], y[7] - y[4] + l_R * y[5]};
  double dp_upper[2] = {0.0, 0.0}, dp_lower[2] = {0.0, 0.0};
  const double v_l0 = accumulator_.static_liquid_volume();
  const double i_leg = leg_.inertance();

  for (int x = 0; x < 2; ++x) {
    const double* blk = y + block_[static_cast<std::size_t>(x)];
    double* dblk = dy + block_[static_cast<std::size_t>(x)];
    const double v_liquid = v_l0 + blk[kVL];
    if (!(v_liquid < accumulator_.parameters().volume)) return 1;  // gas volume exhausted
    double p[kMaxNodes];
    double inflow[kMaxNodes];
    node_pressures(x, y, p);
    std::fill(inflow, inflow + circuit_.num_nodes, 0.0);
    for (int c = 0; c < 2; ++c) {
      const Chamber& ch = chambers_[static_cast<std::size_t>(x)][static_cast<std::size_t>(c)];
      const double delta = d[ch.side], rate = vel[ch.side];
      const double volume =
          ch.upper ? cylinder_.upper_volume(delta) : cylinder_.lower_volume(delta);
      const double volume_rate =
          ch.upper ? cylinder_.upper_volume_rate(rate) : cylinder_.lower_volume_rate(rate);
      const double dp = blk[kDp1 + c];
      const double Q = blk[kQ1 + c];
      dblk[kDp1 + c] = fluid_law_.pressure_rate(volume, volume_rate, dp, -Q);
      dblk[kQ1 + c] =
          (dp - p[0] - valve_pressure_drop(ch.upper, Q) - leg_.pressure_drop(Q)) / i_leg;
      inflow[0] += Q;
      (ch.upper ? dp_upper : dp_lower)[ch.side] = dp;
    }
    for (const Edge& e : edges_) {
      double q = 0.0;
      switch (e.kind) {
        case PartKind::kOrifice:
          q = orifices_[static_cast<std::size_t>(e.part)].flow(p[e.a] - p[e.b]);
          break;
        case PartKind::kPipe: {
          const Pipe& pipe = pipes_[static_cast<std::size_t>(e.part)];
          q = blk[e.state];
          dblk[e.state] = (p[e.a] - p[e.b] - pipe.pressure_drop(q)) / pipe.inertance();
          break;
        }
        case PartKind::kDualSpringDevice: {
          const DualSpringDevice& dev = devices_[static_cast<std::size_t>(e.part)];
          const double xp = blk[e.state], up = blk[e.state + 1];
          dblk[e.state] = up;
          dblk[e.state + 1] = dev.acceleration(xp, up, p[e.a] - p[e.b]);
          q = dev.flow(up);
          break;
        }
      }
      inflow[e.a] -= q;
      inflow[e.b] += q;
    }
    dblk[kDpN] = fluid_law_.pressure_rate(node_volume_[0], 0.0, blk[kDpN], inflow[0]);
    dblk[kVL] = inflow[1];
    for (int j = 2; j < circuit_.num_nodes; ++j)
      dblk[kFirstJunction + j - 2] = fluid_law_.pressure_rate(
          node_volume_[static_cast<std::size_t>(j)], 0.0, blk[kFirstJunction + j - 2], inflow[j]);
  }

  const double A_l = cylinder_.lower_area(), A_u = cylinder_.upper_area();
  const double F_L = v.k_L * d[0] + A_l * dp_lower[0] - A_u * dp_upper[0];
  const double F_R = v.k_R * d[1] + A_l * dp_lower[1] - A_u * dp_upper[1];
  for (int i = 0; i < 4; ++i) dy[i] = y[4 + i];
  dy[4] = (F_L + F_R) / v.m_s;
  dy[5] = (l_L * F_L - l_R * F_R + in.M_x) / v.I_r;
  dy[6] = (-F_L + tyre_force(0, y, in)) / v.m_uL;
  dy[7] = (-F_R + tyre_force(1, y, in)) / v.m_uR;
  for (int i = 0; i < num_states_; ++i)
    if (!std::isfinite(dy[i])) return 1;
  return 0;
}

void PhysicalHisModel::outputs(const double* y, const ExcitationSample& in, double* out) const {
  const auto& v = vehicle_;
  const double d[2] = {y[2] - y[0] - v.l_L * y[1], y[3] - y[0] + v.l_R * y[1]};
  const double A_l = cylinder_.lower_area(), A_u = cylinder_.upper_area();
  const double* a = y + block_[0];
  const double* b = y + block_[1];
  // A: [Lu, Rl], B: [Ll, Ru].
  const double F_L = v.k_L * d[0] + A_l * b[kDp1] - A_u * a[kDp1];
  const double F_R = v.k_R * d[1] + A_l * a[kDp1 + 1] - A_u * b[kDp1 + 1];
  out[kOutZs] = y[0];
  out[kOutTheta] = y[1];
  out[kOutZddS] = (F_L + F_R) / v.m_s;
  out[kOutDeltaL] = d[0];
  out[kOutDeltaR] = d[1];
  out[kOutFL] = F_L;
  out[kOutFR] = F_R;
  out[kOutFtL] = tyre_force(0, y, in);
  out[kOutFtR] = tyre_force(1, y, in);
  out[kOutQA1] = a[kQ1];
  out[kOutQA2] = a[kQ1 + 1];
  out[kOutQB1] = b[kQ1];
  out[kOutQB2] = b[kQ1 + 1];
  for (int x = 0; x < 2; ++x) {
    const double* blk = x == 0 ? a : b;
    double p[kMaxNodes];
    node_pressures(x, y, p);
    double q = 0.0;
    for (const Edge& e : edges_) {
      if (e.a == 0) q += edge_flow(e, blk, p);
      if (e.b == 0) q -= edge_flow(e, blk, p);
    }
    out[x == 0 ? kOutQbA : kOutQbB] = q;
    out[x == 0 ? kOutPNA : kOutPNB] = params_.system_pressure + blk[kDpN];
  }
}

LimitSample PhysicalHisModel::limits(const double* y, const ExcitationSample& in) const {
  LimitSample s;
  const auto& v = vehicle_;
  const double d[2] = {y[2] - y[0] - v.l_L * y[1], y[3] - y[0] + v.l_R * y[1]};
  s.stroke_ratio = std::max(std::abs(d[0]), std::abs(d[1])) / (0.5 * params_.cylinder_stroke);
  s.min_liquid_volume = HUGE_VAL;
  s.min_pressure = HUGE_VAL;
  const double p0 = params_.system_pressure;
  for (int x = 0; x < 2; ++x) {
    const double* blk = y + block_[static_cast<std::size_t>(x)];
    s.min_liquid_volume =
        std::min(s.min_liquid_volume, accumulator_.static_liquid_volume() + blk[kVL]);
    double p[kMaxNodes];
    node_pressures(x, y, p);
    for (int j = 0; j < circuit_.num_nodes; ++j)
      s.min_pressure = std::min(s.min_pressure, p0 + p[j]);
    s.min_pressure = std::min({s.min_pressure, p0 + blk[kDp1], p0 + blk[kDp1 + 1]});
    for (const Edge& e : edges_) {
      if (e.kind != PartKind::kDualSpringDevice) continue;
      const DualSpringDevice& dev = devices_[static_cast<std::size_t>(e.part)];
      const double r = std::abs(blk[e.state]) / dev.parameters().travel_limit;
      if (r > s.device_travel_ratio) {
        s.device_travel_ratio = r;
        s.device_index = e.part;
      }
    }
  }
  s.min_tyre_load = std::min(loads_.tyre_load_L + tyre_spring_damper_force(0, y, in),
                             loads_.tyre_load_R + tyre_spring_damper_force(1, y, in));
  return s;
}

double PhysicalHisModel::energy(const double* y, const ExcitationSample& in) const {
  const auto& v = vehicle_;
  const double d[2] = {y[2] - y[0] - v.l_L * y[1], y[3] - y[0] + v.l_R * y[1]};
  double e = 0.5 * (v.m_s * y[4] * y[4] + v.I_r * y[5] * y[5] + v.m_uL * y[6] * y[6] +
                    v.m_uR * y[7] * y[7]);
  e += 0.5 * (v.k_L * d[0] * d[0] + v.k_R * d[1] * d[1]);
  e += 0.5 * (v.k_tL * (in.z_rL - y[2]) * (in.z_rL - y[2]) +
              v.k_tR * (in.z_rR - y[3]) * (in.z_rR - y[3]));
  for (int x = 0; x < 2; ++x) {
    const double* blk = y + block_[static_cast<std::size_t>(x)];
    for (int c = 0; c < 2; ++c) {
      const Chamber& ch = chambers_[static_cast<std::size_t>(x)][static_cast<std::size_t>(c)];
      const double volume =
          ch.upper ? cylinder_.upper_volume(d[ch.side]) : cylinder_.lower_volume(d[ch.side]);
      e += fluid_law_.elastic_energy(volume, blk[kDp1 + c]);
      e += 0.5 * leg_.inertance() * blk[kQ1 + c] * blk[kQ1 + c];
    }
    e += fluid_law_.elastic_energy(node_volume_[0], blk[kDpN]);
    for (int j = 2; j < circuit_.num_nodes; ++j)
      e += fluid_law_.elastic_energy(node_volume_[static_cast<std::size_t>(j)],
                                     blk[kFirstJunction + j - 2]);
    e += accumulator_.stored_energy(accumulator_.static_liquid_volume() + blk[kVL]);
    for (const Edge& ed : edges_) {
      if (ed.kind == PartKind::kPipe) {
        const double q = blk[ed.state];
        e += 0.5 * pipes_[static_cast<std::size_t>(ed.part)].inertance() * q * q;
      } else if (ed.kind == PartKind::kDualSpringDevice) {
        e += devices_[static_cast<std::size_t>(ed.part)].stored_energy(blk[ed.state],
                                                                       blk[ed.state + 1]);
      }
    }
  }
  return e;
}

double PhysicalHisModel::fluid_volume(int x, const double* y) const {
  if (x != 0 && x != 1) throw std::out_of_range("fluid_volume: pipeline must be 0 (A) or 1 (B)");
  const auto& v = vehicle_;
  const double d[2] = {y[2] - y[0] - v.l_L * y[1], y[3] - y[0] + v.l_R * y[1]};
  const double* blk = y + block_[static_cast<std::size_t>(x)];
  double w = 0.0;
  for (int c = 0; c < 2; ++c) {
    const Chamber& ch = chambers_[static_cast<std::size_t>(x)][static_cast<std::size_t>(c)];
    const double volume =
        ch.upper ? cylinder_.upper_volume(d[ch.side]) : cylinder_.lower_volume(d[ch.side]);
    w += fluid_law_.reference_volume(volume, blk[kDp1 + c]);
  }
  w += fluid_law_.reference_volume(node_volume_[0], blk[kDpN]);
  for (int j = 2; j < circuit_.num_nodes; ++j)
    w += fluid_law_.reference_volume(node_volume_[static_cast<std::size_t>(j)],
                                     blk[kFirstJunction + j - 2]);
  w += accumulator_.static_liquid_volume() + blk[kVL];
  return w;
}

}  // namespace hisnet::physical
