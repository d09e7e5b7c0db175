/// \file RigidBladeLinearization.cpp
/// Analytic in-vacuo linearization of the rigid blade (RigidBlade::linearize).
///
/// In angle space a = (beta, zeta, theta) the structural equation is
///   A^T g(a, a', a'') - A^T s(a) + D q' + K_phi phi = Q_ext,   a = A q + c,
/// with g the inertial generalized force (d'Alembert), s the flap-lag-pitch spring force
/// -dV/da, D the viscous dampers and K_phi the torsion spring on the elastic twist. The
/// matrices are A^T (dg/da'', dg/da' , dg/da - ds/da) A plus the dampers and K_phi, with
/// a'' = A q''0 + bias at the free acceleration q''0.

#include <cmath>

#include "engine/structure/RigidBlade.hpp"

namespace rotorsweep::structure {

namespace {

const Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

Vec3 centripetal(const Vec3& v) { return Vec3(-v.x(), -v.y(), 0.0); }

/// Derivatives of p(a) = e x + Ry(-beta) Rz(-zeta) Rx(theta) rho: each one-angle rotation
/// commutes with its generator, so d^(i+j+k) p / dbeta^i dzeta^j dtheta^k =
/// B Gy^i Z Gz^j X Gx^k rho with Gy = -[y]x, Gz = -[z]x, Gx = [x]x (orders up to 3).
class PointDerivatives {
 public:
  PointDerivatives(const Mat3& B, const Mat3& Z, const Mat3& X, const Vec3& rho, double e) {
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j)
        for (int k = 0; i + j + k <= 3; ++k) {
          Vec3 v = rho;
          for (int n = 0; n < k; ++n) v = kX.cross(v);
          v = X * v;
          for (int n = 0; n < j; ++n) v = -kZ.cross(v);
          v = Z * v;
          for (int n = 0; n < i; ++n) v = -kY.cross(v);
          d_[i][j][k] = B * v;
        }
    d_[0][0][0] += e * kX;
  }
  const Vec3& p() const { return d_[0][0][0]; }
  /// Derivative along the angles listed (each 0, 1 or 2; -1 for none).
  const Vec3& d(int a, int b = -1, int c = -1) const {
    int n[3] = {0, 0, 0};
    for (int x : {a, b, c})
      if (x >= 0) ++n[x];
    return d_[n[0]][n[1]][n[2]];
  }

 private:
  Vec3 d_[4][4][4];
};

Mat3 rot_x(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

}  // namespace

void RigidBlade::inertia_jacobians(const BladePose& pose, const Vec3& accel, Mat3& dg_dacc,
                                   Mat3& dg_drate, Mat3& dg_da) const {
  const Vec3& a = pose.angles.a;
  const Vec3& w = pose.angles.rate;
  if (params_.small_angle) {
    dg_dacc = M0_;
    dg_drate = C0_;
    dg_da = K0_;
    for (int j = 0; j < 3; ++j) {
      dg_dacc += a(j) * M1_[j];
      dg_drate += a(j) * C1_[j];
      dg_da.col(j) += M1_[j] * accel + C1_[j] * w;
    }
    for (int k = 0; k < 3; ++k) {
      dg_drate.row(k) += (w.transpose() * (G_[k] + G_[k].transpose()));
      dg_da.row(k) += (a.transpose() * (F2_[k] + F2_[k].transpose()));
    }
    return;
  }
  dg_dacc.setZero();
  dg_drate.setZero();
  dg_da.setZero();
  for (const auto& mp : mass_points_) {
    const Mat3 X = rot_x(a(2) + std::atan2(mp.sin_twist, mp.cos_twist));
    const PointDerivatives P(pose.B, pose.Z, X, Vec3(mp.s, mp.y, 0.0), params_.hinge_offset);
    Vec3 v = Vec3::Zero(), acc = centripetal(P.p());
    for (int l = 0; l < 3; ++l) {
      v += P.d(l) * w(l);
      acc += P.d(l) * accel(l);
      for (int n = 0; n < 3; ++n) acc += P.d(l, n) * (w(l) * w(n));
    }
    acc += 2.0 * kZ.cross(v);
    for (int j = 0; j < 3; ++j) {
      Vec3 d2w = Vec3::Zero(), d2acc = Vec3::Zero(), d3ww = Vec3::Zero();
      for (int l = 0; l < 3; ++l) {
        d2w += P.d(l, j) * w(l);
        d2acc += P.d(l, j) * accel(l);
        for (int n = 0; n < 3; ++n) d3ww += P.d(l, n, j) * (w(l) * w(n));
      }
      const Vec3 dacc_drate = 2.0 * d2w + 2.0 * kZ.cross(P.d(j));
      const Vec3 dacc_da = d2acc + d3ww + 2.0 * kZ.cross(d2w) + centripetal(P.d(j));
      for (int k = 0; k < 3; ++k) {
        dg_dacc(k, j) += mp.m * P.d(k).dot(P.d(j));
        dg_drate(k, j) += mp.m * P.d(k).dot(dacc_drate);
        dg_da(k, j) += mp.m * (P.d(k, j).dot(acc) + P.d(k).dot(dacc_da));
      }
    }
  }
}

Mat3 RigidBlade::spring_force_jacobian(const Vec3& a) const {
  // Second pitch derivative of K = rho N (spring_matrix): rho'' N + 2 rho' N' + rho N''.
  const double R = params_.flap_lag_coupling;
  const double kb = spring_[0], kz = spring_[1], d = kb - kz;
  const double c = std::cos(a(2)), s = std::sin(a(2));
  const double s2 = s * s, sin2 = 2.0 * c * s, cos2 = c * c - s2;
  const double series = R * (1.0 - R) * d * d;
  const double det = kb * kz + series * s2;
  const double ddet = series * sin2, dddet = 2.0 * series * cos2;
  // As spring_matrix: rho = 1 where the series term vanishes; constant when it always does.
  const bool plain = series == 0.0 || kb * kz == 0.0;
  const double rho = series * s2 == 0.0 ? 1.0 : kb * kz / det;
  const double drho = plain ? 0.0 : -kb * kz * ddet / (det * det);
  const double ddrho =
      plain ? 0.0 : -kb * kz * (dddet / (det * det) - 2.0 * ddet * ddet / (det * det * det));
  Eigen::Matrix2d N, dN, ddN;
  N << kb - R * s2 * d, R * c * s * d, R * c * s * d, kz + R * s2 * d;
  dN << -R * d * sin2, R * d * cos2, R * d * cos2, R * d * sin2;
  ddN << -2.0 * R * d * cos2, -2.0 * R * d * sin2, -2.0 * R * d * sin2, 2.0 * R * d * cos2;
  const Eigen::Matrix2d ddK = ddrho * N + 2.0 * drho * dN + rho * ddN;
  const SpringMatrix k = spring_matrix(a(2));
  const Eigen::Vector2d u(a(0) - params_.precone, a(1));
  const Eigen::Vector2d dKu = k.dK * u;
  Mat3 J;
  J.topLeftCorner<2, 2>() = -k.K;
  J.block<2, 1>(0, 2) = -dKu;
  J.block<1, 2>(2, 0) = -dKu.transpose();
  J(2, 2) = -0.5 * u.dot(ddK * u);
  return J;
}

StructuralMatrices RigidBlade::linearize(const DofVec& q, const DofVec& qd,
                                         const PitchInput& pitch) const {
  const BladePose ps = pose(angles(q, qd, pitch));
  DofMat M;
  DofVec f;
  structural(ps, q, qd, M, f);
  const DofVec qdd = M.ldlt().solve(f);
  const Vec3 accel = A_ * qdd + ps.angles.accel_bias;
  Mat3 dg_dacc, dg_drate, dg_da;
  inertia_jacobians(ps, accel, dg_dacc, dg_drate, dg_da);
  const Eigen::MatrixXd A = A_;
  StructuralMatrices out;
  out.M = A.transpose() * dg_dacc * A;
  out.G = A.transpose() * dg_drate * A;
  out.K = A.transpose() * (dg_da - spring_force_jacobian(ps.angles.a)) * A;
  for (int k = 0; k < 3; ++k) {
    const int i = index_[k];
    if (i < 0) continue;
    out.G(i, i) += damper_[k];
    if (k == 2) out.K(i, i) += spring_[2];
  }
  return out;
}

}  // namespace rotorsweep::structure
