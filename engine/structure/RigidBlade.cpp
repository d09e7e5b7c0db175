#include "engine/structure/RigidBlade.hpp"

#include <cmath>

#include "engine/core/GaussLegendre.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep::structure {

namespace {

const Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

Mat3 rot_y(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
/// z x (z x v): the centripetal operator of a unit spin about z.
Vec3 centripetal(const Vec3& v) { return Vec3(-v.x(), -v.y(), 0.0); }

// Without twist every inertial term is a polynomial of degree <= 2 in the span coordinate,
// so 2 Gauss points are exact; with twist the chordwise points turn along the span and 6
// points integrate the (smooth) trigonometric dependence to roundoff for |twist| < 30 deg.
constexpr int kSpanMassPointsUntwisted = 2;
constexpr int kSpanMassPointsTwisted = 6;

}  // namespace

RigidBlade::RigidBlade(const RigidBladeParams& params) : params_(params) {
  const auto& p = params_;
  const bool active[3] = {p.dofs.flap, p.dofs.lag, p.dofs.torsion};
  const char* names[3] = {"flap", "lag", "torsion"};
  for (int k = 0; k < 3; ++k) {
    if (active[k]) {
      index_[k] = ndof_++;
      dof_names_.push_back(names[k]);
    }
  }
  A_ = Jac3::Zero(3, ndof_);
  if (index_[0] >= 0) {
    A_(0, index_[0]) = 1.0;
    A_(2, index_[0]) = -p.pitch_flap;
  }
  if (index_[1] >= 0) {
    A_(1, index_[1]) = 1.0;
    A_(2, index_[1]) = -p.pitch_lag;
  }
  if (index_[2] >= 0) A_(2, index_[2]) = 1.0;

  // Mass: uniform outboard of the hinge, normalized so that I_beta = 1.
  const double e = p.hinge_offset;
  const double span = 1.0 - e;
  const double m_per_length = 3.0 / (span * span * span);
  const double xi = p.cg_offset * p.chord;
  const double km = p.radius_of_gyration * p.chord;
  const double d = std::sqrt(std::max(0.0, km * km - xi * xi));
  const int n_span = p.twist == 0.0 ? kSpanMassPointsUntwisted : kSpanMassPointsTwisted;
  const GaussRule rule = gauss_legendre(n_span, 0.0, span);
  for (int i = 0; i < n_span; ++i) {
    const double s = rule.nodes[i];
    const double m = 0.5 * m_per_length * rule.weights[i];
    const double twist = p.twist * (e + s);
    const double ct = std::cos(twist), st = std::sin(twist);
    mass_points_.push_back({s, xi + d, m, ct, st});
    mass_points_.push_back({s, xi - d, m, ct, st});
    mass_ += 2.0 * m;
  }

  // Linearized inertial operator about a = 0 (angle space), and the uncoupled inertias and
  // centrifugal stiffnesses that size the springs.
  zero_pose_ = pose(BladeAngles{});
  const BladePose& zero = zero_pose_;
  for (const auto& mp : mass_points_) {
    Vec3 pos, hess;
    Mat3 Pa, frame;
    exact_point(zero, mp.s, mp.y, mp.cos_twist, mp.sin_twist, pos, Pa, hess, frame);
    M0_ += mp.m * Pa.transpose() * Pa;
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) {
        C0_(k, l) += 2.0 * mp.m * Pa.col(k).dot(kZ.cross(Vec3(Pa.col(l))));
        K0_(k, l) += mp.m * Pa.col(k).dot(centripetal(Pa.col(l)));
      }
    }
    // Second-derivative (geometric) part: d/da_l of dp/da_k . centripetal(p).
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) {
        BladeAngles unit;
        unit.rate = Vec3::Zero();
        unit.rate(k) += 1.0;
        unit.rate(l) += 1.0;
        Vec3 hkl_p, hk, hl;
        Mat3 P1, F1;
        Vec3 x1;
        exact_point(pose(unit), mp.s, mp.y, mp.cos_twist, mp.sin_twist, x1, P1, hkl_p, F1);
        BladeAngles uk, ul;
        uk.rate(k) = 1.0;
        ul.rate(l) = 1.0;
        exact_point(pose(uk), mp.s, mp.y, mp.cos_twist, mp.sin_twist, x1, P1, hk, F1);
        exact_point(pose(ul), mp.s, mp.y, mp.cos_twist, mp.sin_twist, x1, P1, hl, F1);
        // Polarization: H(ek+el) = Hkk + 2Hkl + Hll -> Hkl = (H(ek+el) - Hkk - Hll) / 2.
        const Vec3 Hkl = 0.5 * (hkl_p - hk - hl);
        K0_(k, l) += mp.m * Hkl.dot(centripetal(pos));
      }
    }
  }
  const double freq[3] = {p.flap_frequency, p.lag_frequency, p.torsion_frequency};
  const double zeta[3] = {p.damping_flap, p.damping_lag, p.damping_torsion};
  const char* ptr[3] = {"/rotor/blade/flap_frequency_per_rev", "/rotor/blade/lag_frequency_per_rev",
                        "/rotor/blade/torsion_frequency_per_rev"};
  for (int k = 0; k < 3; ++k) {
    inertia0_[k] = M0_(k, k);
    spring_[k] = freq[k] * freq[k] * M0_(k, k) - K0_(k, k);
    damper_[k] = 2.0 * zeta[k] * freq[k] * M0_(k, k);
    if (active[k] && spring_[k] < -1e-12 * M0_(k, k)) {
      const double fmin = std::sqrt(K0_(k, k) / M0_(k, k));
      throw SpecError(ptr[k], "must be at least the centrifugal frequency " + std::to_string(fmin) +
                                  " /rev of this blade (a spring cannot be negative)");
    }
    spring_[k] = std::max(spring_[k], 0.0);
  }
}

int RigidBlade::dof_index(const std::string& name) const {
  if (name == "flap") return index_[0];
  if (name == "lag") return index_[1];
  if (name == "torsion") return index_[2];
  return -1;
}

BladeAngles RigidBlade::angles(const DofVec& q, const DofVec& qd, const PitchInput& pitch) const {
  BladeAngles ang;
  ang.a(0) = index_[0] >= 0 ? q(index_[0]) : params_.precone;
  ang.a(1) = index_[1] >= 0 ? q(index_[1]) : 0.0;
  ang.rate(0) = index_[0] >= 0 ? qd(index_[0]) : 0.0;
  ang.rate(1) = index_[1] >= 0 ? qd(index_[1]) : 0.0;
  const double phi = index_[2] >= 0 ? q(index_[2]) : 0.0;
  const double phid = index_[2] >= 0 ? qd(index_[2]) : 0.0;
  ang.a(2) = pitch.theta + phi - params_.pitch_flap * ang.a(0) - params_.pitch_lag * ang.a(1);
  ang.rate(2) =
      pitch.theta_dot + phid - params_.pitch_flap * ang.rate(0) - params_.pitch_lag * ang.rate(1);
  ang.accel_bias = Vec3(0.0, 0.0, pitch.theta_ddot);
  return ang;
}

BladePose RigidBlade::pose(const BladeAngles& ang) const {
  BladePose p;
  p.angles = ang;
  p.B = rot_y(-ang.a(0));
  p.cos_lag = std::cos(ang.a(1));
  p.sin_lag = std::sin(ang.a(1));
  p.Z << p.cos_lag, p.sin_lag, 0, -p.sin_lag, p.cos_lag, 0, 0, 0, 1;  // Rz(-zeta)
  p.BZ = p.B * p.Z;
  p.cos_pitch = std::cos(ang.a(2));
  p.sin_pitch = std::sin(ang.a(2));
  return p;
}

void RigidBlade::exact_point(const BladePose& pose, double s, double y, double cos_twist,
                             double sin_twist, Vec3& p, Mat3& Pa, Vec3& hess_rate,
                             Mat3& section) const {
  const Mat3& B = pose.B;
  const Mat3& Z = pose.Z;
  // X = Rx(theta + twist) from the angle-addition formulas (no trigonometry per point).
  const double c = pose.cos_pitch * cos_twist - pose.sin_pitch * sin_twist;
  const double sn = pose.sin_pitch * cos_twist + pose.cos_pitch * sin_twist;
  Mat3 X;
  X << 1, 0, 0, 0, c, -sn, 0, sn, c;
  section.noalias() = pose.BZ * X;
  const Vec3& w = pose.angles.rate;
  if (y == 0.0) {
    // A point on the feathering axis (every aerodynamic station): the pitch terms vanish.
    const Vec3 zu0 = s * Z.col(0);
    const Vec3 zsz_u0 = s * Z.col(1);
    p = params_.hinge_offset * kX + s * pose.BZ.col(0);
    Pa.col(0) = -(B * kY.cross(zu0));
    Pa.col(1) = -(B * zsz_u0);
    Pa.col(2).setZero();
    const Vec3 h_bb = B * kY.cross(kY.cross(zu0));
    const Vec3 h_zz = -s * pose.BZ.col(0);
    const Vec3 h_bz = B * kY.cross(zsz_u0);
    hess_rate = h_bb * w(0) * w(0) + h_zz * w(1) * w(1) + 2.0 * h_bz * w(0) * w(1);
    return;
  }
  const Vec3 u0(s, c * y, sn * y);      // X rho, rho = (s, y, 0)
  const Vec3 u1(0.0, -sn * y, c * y);   // X Sx rho
  const Vec3 u2(0.0, -c * y, -sn * y);  // X Sx^2 rho
  p = params_.hinge_offset * kX + pose.BZ * u0;
  const Vec3 zu0 = Z * u0;
  const Vec3 zsz_u0 = Z * kZ.cross(u0);
  const Vec3 zu1 = Z * u1;
  Pa.col(0) = -(B * kY.cross(zu0));
  Pa.col(1) = -(B * zsz_u0);
  Pa.col(2) = B * zu1;
  const Vec3 h_bb = B * kY.cross(kY.cross(zu0));
  const Vec3 h_zz = B * (Z * kZ.cross(kZ.cross(u0)));
  const Vec3 h_tt = B * (Z * u2);
  const Vec3 h_bz = B * kY.cross(zsz_u0);
  const Vec3 h_bt = -(B * kY.cross(zu1));
  const Vec3 h_zt = -(B * (Z * kZ.cross(u1)));
  hess_rate = h_bb * w(0) * w(0) + h_zz * w(1) * w(1) + h_tt * w(2) * w(2) +
              2.0 * (h_bz * w(0) * w(1) + h_bt * w(0) * w(2) + h_zt * w(1) * w(2));
}

void RigidBlade::point(double r, double y, const BladePose& pose, PointKinematics& out) const {
  const BladeAngles& ang = pose.angles;
  const double s = r - params_.hinge_offset;
  const double twist = params_.twist * r;
  const double ct = twist == 0.0 ? 1.0 : std::cos(twist);
  const double st = twist == 0.0 ? 0.0 : std::sin(twist);
  out.pitch = ang.a(2) + twist;
  if (!params_.small_angle) {
    Mat3 Pa;
    Vec3 hess;
    exact_point(pose, s, y, ct, st, out.p, Pa, hess, out.section);
    out.frame = pose.BZ;
    out.v.noalias() = Pa * ang.rate;
    out.accel_bias.noalias() = Pa * ang.accel_bias;
    out.accel_bias += hess;
    out.J.noalias() = Pa * A_;
    out.pitch_rate = ang.rate(2) + ang.rate(0) * pose.sin_lag;
    out.pitch_rate_dq = A_.row(2) + pose.sin_lag * A_.row(0);
    out.pitch_accel_bias = ang.accel_bias(2) + ang.rate(0) * ang.rate(1) * pose.cos_lag;
    return;
  }
  // First order in the blade angles about the undeflected blade (zero control pitch).
  const BladePose& zero = zero_pose_;
  Vec3 p0, hess;
  Mat3 P0, section0;
  exact_point(zero, s, y, ct, st, p0, P0, hess, section0);
  out.p = p0 + P0 * ang.a;
  out.v = P0 * ang.rate;
  out.accel_bias = P0 * ang.accel_bias;
  out.J = P0 * A_;
  Mat3 dframe = Mat3::Zero();  // -Sy beta - Sz zeta applied to the identity
  for (int c = 0; c < 3; ++c) {
    const Vec3 e = Mat3::Identity().col(c);
    dframe.col(c) = -ang.a(0) * kY.cross(e) - ang.a(1) * kZ.cross(e);
  }
  out.frame = Mat3::Identity() + dframe;
  out.section = out.frame;
  out.pitch_rate = ang.rate(2);
  out.pitch_rate_dq = A_.row(2);
  out.pitch_accel_bias = ang.accel_bias(2);
}

Vec3 RigidBlade::spring_force(const Vec3& a) const {
  const double rt = params_.flap_lag_coupling * a(2);
  const double c = std::cos(rt), s = std::sin(rt);
  const double db = a(0) - params_.precone, z = a(1);
  const double uf = db * c + z * s;   // along the principal flap-bending direction
  const double ul = -db * s + z * c;  // along the principal lag-bending direction
  const double kb = spring_[0], kz = spring_[1];
  Vec3 f;
  f(0) = -(kb * uf * c - kz * ul * s);
  f(1) = -(kb * uf * s + kz * ul * c);
  f(2) = params_.small_angle ? 0.0 : -params_.flap_lag_coupling * uf * ul * (kb - kz);
  return f;
}

void RigidBlade::structural(const BladePose& pose, const DofVec& q, const DofVec& qd, DofMat& M,
                            DofVec& f) const {
  const BladeAngles& ang = pose.angles;
  M.setZero(ndof_, ndof_);
  f.setZero(ndof_);
  if (params_.small_angle) {
    M.noalias() = A_.transpose() * M0_ * A_;
    const Vec3 g = M0_ * ang.accel_bias + C0_ * ang.rate + K0_ * ang.a;
    f.noalias() -= A_.transpose() * g;
  } else {
    Vec3 p, hess;
    Mat3 Pa, frame;
    Jac3 J(3, ndof_);
    for (const auto& mp : mass_points_) {
      exact_point(pose, mp.s, mp.y, mp.cos_twist, mp.sin_twist, p, Pa, hess, frame);
      J.noalias() = Pa * A_;
      const Vec3 v = Pa * ang.rate;
      const Vec3 ab = Pa * ang.accel_bias + hess + 2.0 * kZ.cross(v) + centripetal(p);
      M.noalias() += mp.m * J.transpose() * J;
      f.noalias() -= mp.m * J.transpose() * ab;
    }
  }
  f.noalias() += A_.transpose() * spring_force(ang.a);
  for (int k = 0; k < 3; ++k) {
    const int i = index_[k];
    if (i < 0) continue;
    f(i) -= damper_[k] * qd(i);
    if (k == 2) f(i) -= spring_[2] * q(i);
  }
}

void RigidBlade::inertial_resultant(const BladePose& pose, const DofVec& qdd, Vec3& force,
                                    Vec3& moment) const {
  const BladeAngles& ang = pose.angles;
  force.setZero();
  moment.setZero();
  const Vec3 add = A_ * qdd + ang.accel_bias;
  const BladePose& zero = zero_pose_;
  for (const auto& mp : mass_points_) {
    Vec3 p, hess;
    Mat3 Pa, frame;
    Vec3 acc;
    if (params_.small_angle) {
      exact_point(zero, mp.s, mp.y, mp.cos_twist, mp.sin_twist, p, Pa, hess, frame);
      p += Pa * ang.a;
      acc = Pa * add + 2.0 * kZ.cross(Vec3(Pa * ang.rate)) + centripetal(p);
    } else {
      exact_point(pose, mp.s, mp.y, mp.cos_twist, mp.sin_twist, p, Pa, hess, frame);
      acc = Pa * add + hess + 2.0 * kZ.cross(Vec3(Pa * ang.rate)) + centripetal(p);
    }
    force += mp.m * acc;
    moment += mp.m * p.cross(acc);
  }
}

}  // namespace rotorsweep::structure
