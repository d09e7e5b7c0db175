#include "engine/structure/RigidBlade.hpp"

#include <algorithm>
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

/// The generator of angle k at zero deflection applied to v: dT/da_k at a = 0 for
/// T = Ry(-beta) Rz(-zeta) Rx(theta), i.e. -y x v, -z x v, x x v.
Vec3 generator(int k, const Vec3& v) {
  return k == 0 ? Vec3(-kY.cross(v)) : k == 1 ? Vec3(-kZ.cross(v)) : Vec3(kX.cross(v));
}

/// Taylor coefficients at a = 0 of the position of a point rho (in the pitched, twisted
/// section at zero root pitch) outboard of the hinge: since T is a product of one-angle
/// rotations in the order flap, lag, pitch, d^n p / da_i da_j ... = G_i G_j ... rho with the
/// indices sorted (flap left of lag left of pitch).
struct PointTaylor {
  Vec3 d1[3];        ///< dp/da_k
  Vec3 d2[3][3];     ///< d2p/da_k da_l
  Vec3 d3[3][3][3];  ///< d3p/da_k da_l da_m
};
PointTaylor point_taylor(const Vec3& rho) {
  PointTaylor t;
  for (int k = 0; k < 3; ++k) t.d1[k] = generator(k, rho);
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) {
      const int i = std::min(k, l), j = std::max(k, l);
      t.d2[k][l] = generator(i, generator(j, rho));
      for (int m = 0; m < 3; ++m) {
        int s[3] = {k, l, m};
        std::sort(s, s + 3);
        t.d3[k][l][m] = generator(s[0], generator(s[1], generator(s[2], rho)));
      }
    }
  }
  return t;
}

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

  // Taylor coefficients about a = 0 (angle space) of the inertial generalized force, to
  // second order in (a, a', a''): g = M(a) a'' + G[a', a'] + C0 a' + C1[a, a'] + F0 + K0 a +
  // F2[a, a] (the small-angle model), and the uncoupled inertias and centrifugal stiffnesses
  // that size the springs (M0, K0).
  for (const auto& mp : mass_points_) {
    const Vec3 rho(mp.s, mp.cos_twist * mp.y, mp.sin_twist * mp.y);
    const Vec3 p0 = e * kX + rho;
    const PointTaylor t = point_taylor(rho);
    const double m = mp.m;
    for (int k = 0; k < 3; ++k) {
      F0_(k) += m * t.d1[k].dot(centripetal(p0));
      for (int l = 0; l < 3; ++l) {
        M0_(k, l) += m * t.d1[k].dot(t.d1[l]);
        C0_(k, l) += 2.0 * m * t.d1[k].dot(kZ.cross(t.d1[l]));
        K0_(k, l) += m * (t.d1[k].dot(centripetal(t.d1[l])) + t.d2[k][l].dot(centripetal(p0)));
        for (int j = 0; j < 3; ++j) {
          M1_[j](k, l) += m * (t.d2[k][j].dot(t.d1[l]) + t.d1[k].dot(t.d2[l][j]));
          G_[k](l, j) += m * t.d1[k].dot(t.d2[l][j]);
          C1_[j](k, l) +=
              2.0 * m * (t.d2[k][j].dot(kZ.cross(t.d1[l])) + t.d1[k].dot(kZ.cross(t.d2[l][j])));
          F2_[k](l, j) +=
              m * (0.5 * t.d1[k].dot(centripetal(t.d2[l][j])) +
                   t.d2[k][l].dot(centripetal(t.d1[j])) + 0.5 * t.d3[k][l][j].dot(centripetal(p0)));
        }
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
  // Small angles: velocities to first order in the blade angles (the undeflected point's
  // position, the first-order frame), so that U_T = (e + s)(1) - s zeta' + mu sin psi -
  // mu zeta cos psi and U_P = lambda + s beta' + mu beta cos psi for an axis point.
  const Vec3 rho(s, ct * y, st * y);
  out.p = params_.hinge_offset * kX + rho;
  Mat3 P0;
  for (int k = 0; k < 3; ++k) P0.col(k) = generator(k, rho);
  out.v.noalias() = P0 * ang.rate;
  out.accel_bias.noalias() = P0 * ang.accel_bias;
  out.J.noalias() = P0 * A_;
  // Flap-lag frame to first order: chord axis y + zeta x, normal z - beta x; the span axis
  // stays x so that moments about the undeflected hinge axes are the generalized forces.
  out.frame << 1.0, ang.a(1), -ang.a(0), 0.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  out.section = out.frame;
  out.pitch_rate = ang.rate(2);
  out.pitch_rate_dq = A_.row(2);
  out.pitch_accel_bias = ang.accel_bias(2);
}

Vec3 RigidBlade::small_angle_inertia(const Vec3& a, const Vec3& rate, const Vec3& accel,
                                     Mat3* mass) const {
  Mat3 Ma = M0_, Ca = C0_;
  for (int j = 0; j < 3; ++j) {
    Ma += a(j) * M1_[j];
    Ca += a(j) * C1_[j];
  }
  Vec3 g = Ma * accel + Ca * rate + F0_ + K0_ * a;
  for (int k = 0; k < 3; ++k) g(k) += rate.dot(G_[k] * rate) + a.dot(F2_[k] * a);
  if (mass) *mass = Ma;
  return g;
}

RigidBlade::SpringMatrix RigidBlade::spring_matrix(double theta) const {
  // Ormiston-Hodges: flexibility C = (1 - R) D^-1 + R T^T D^-1 T (hub springs unrotated in
  // series with blade springs rotated by theta), D = diag(kb, kz). Closed form of C^-1:
  // K = rho N, N = [[kb - R s^2 d, R c s d], [R c s d, kz + R s^2 d]], d = kb - kz,
  // rho = kb kz / (kb kz + R (1 - R) s^2 d^2) (= 1 when the series term vanishes).
  const double R = params_.flap_lag_coupling;
  const double kb = spring_[0], kz = spring_[1], d = kb - kz;
  const double c = std::cos(theta), s = std::sin(theta);
  const double s2 = s * s, cs = c * s, sin2 = 2.0 * cs, cos2 = c * c - s2;
  const double series = R * (1.0 - R) * d * d;
  const double det = kb * kz + series * s2;
  const double rho = series * s2 == 0.0 ? 1.0 : kb * kz / det;
  const double drho = series * s2 == 0.0 ? 0.0 : -kb * kz * series * sin2 / (det * det);
  Eigen::Matrix2d N, dN;
  N << kb - R * s2 * d, R * cs * d, R * cs * d, kz + R * s2 * d;
  dN << -R * d * sin2, R * d * cos2, R * d * cos2, R * d * sin2;
  SpringMatrix out;
  out.K = rho * N;
  out.dK = rho * dN + drho * N;
  return out;
}

Vec3 RigidBlade::spring_force(const Vec3& a) const {
  const SpringMatrix k = spring_matrix(a(2));
  const Eigen::Vector2d u(a(0) - params_.precone, a(1));
  const Eigen::Vector2d fu = -(k.K * u);
  return Vec3(fu(0), fu(1), -0.5 * u.dot(k.dK * u));
}

void RigidBlade::structural(const BladePose& pose, const DofVec& q, const DofVec& qd, DofMat& M,
                            DofVec& f) const {
  const BladeAngles& ang = pose.angles;
  M.setZero(ndof_, ndof_);
  f.setZero(ndof_);
  if (params_.small_angle) {
    Mat3 Ma;
    const Vec3 g = small_angle_inertia(ang.a, ang.rate, ang.accel_bias, &Ma);
    M.noalias() = A_.transpose() * Ma * A_;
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
  if (params_.small_angle) {
    // Force to first order; moment about the hinge from the generalized inertial forces of
    // the equations of motion along the undeflected hinge axes (flap -y, lag -z, pitch x),
    // so that the root moments are those the hinge springs balance.
    for (const auto& mp : mass_points_) {
      const Vec3 rho(mp.s, mp.cos_twist * mp.y, mp.sin_twist * mp.y);
      Mat3 P0;
      for (int k = 0; k < 3; ++k) P0.col(k) = generator(k, rho);
      const Vec3 p = params_.hinge_offset * kX + rho + P0 * ang.a;
      force += mp.m * (P0 * add + 2.0 * kZ.cross(Vec3(P0 * ang.rate)) + centripetal(p));
    }
    const Vec3 g = small_angle_inertia(ang.a, ang.rate, add, nullptr);
    moment = params_.hinge_offset * kX.cross(force) - g(0) * kY - g(1) * kZ + g(2) * kX;
    return;
  }
  for (const auto& mp : mass_points_) {
    Vec3 p, hess;
    Mat3 Pa, frame;
    exact_point(pose, mp.s, mp.y, mp.cos_twist, mp.sin_twist, p, Pa, hess, frame);
    const Vec3 acc = Pa * add + hess + 2.0 * kZ.cross(Vec3(Pa * ang.rate)) + centripetal(p);
    force += mp.m * acc;
    moment += mp.m * p.cross(acc);
  }
}

}  // namespace rotorsweep::structure
