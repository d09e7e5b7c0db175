#pragma once
/// \file RigidBlade.hpp
/// Spring-restrained rigid blade with flap, lag and feathering (torsion) degrees of freedom.
///
/// Hinge sequence from the hub outward: flap hinge, lag hinge (coincident, at radius e),
/// feathering bearing. The blade outboard of e is rigid with uniform mass; each section has
/// its mass at two chordwise points that reproduce the cg offset x_I and the radius of
/// gyration k_m about the feathering axis. Springs at the hinges are sized so that each dof
/// alone has the requested rotating frequency in the hub plane (beta = zeta = 0, zero pitch;
/// centrifugal stiffness from the same kinematics); precone is the flap spring's relaxed
/// angle. Flap and lag springs follow Ormiston and Hodges (1972): hub springs in series with
/// blade springs rotated by the root pitch, blade fraction of the flexibility R.
///
/// Generalized coordinates q: the active subset of (beta, zeta, phi), with phi the elastic
/// twist at the feathering bearing. Blade angles a = (beta, zeta, theta) with
/// theta = theta_c(psi) + phi - K_P_beta beta - K_P_zeta zeta (pitch-flap and pitch-lag
/// couplings are kinematic). Held dofs are coordinates fixed at beta = precone, zeta = 0,
/// phi = 0; their springs stay in the spring energy.
///
/// Equations (nondimensional, Omega = 1, masses over I_beta / R^3 so the flap inertia about
/// the hinge is 1): M(q) q'' = f(psi, q, q') + Q_ext, from d'Alembert's principle in the
/// rotating frame: sum over mass points of m J^T (a_rel + 2 z x v + z x (z x p)).
///
/// small_angle reproduces Ormiston and Hodges (1972) / Johnson (Helicopter Theory ch. 12,
/// Rotorcraft Aeromechanics ch. 16): inertial loads are the second-order Taylor polynomial
/// of the exact ones about a = 0 (central hinge, line mass: beta'' + beta (1 - 2 zeta') and
/// zeta'' + 2 beta beta'), point velocities to first order (U_T = r - s zeta' + mu sin psi -
/// mu zeta cos psi, U_P = lambda + s beta' + mu beta cos psi with s = r - e), positions and
/// moment arms undeflected, and root moments about the undeflected hinge axes equal to the
/// generalized forces of the equations.

#include <array>
#include <string>
#include <vector>

#include "engine/structure/BladeKinematics.hpp"
#include "engine/structure/RigidBladeParams.hpp"
#include "engine/structure/StructuralMatrices.hpp"

namespace rotorsweep::structure {

class RigidBlade {
 public:
  /// Throws SpecError (pointer under /rotor/blade) when a requested frequency is below the
  /// centrifugal stiffening of its dof, which would need a negative spring.
  explicit RigidBlade(const RigidBladeParams& params);

  const RigidBladeParams& params() const { return params_; }
  int num_dofs() const { return ndof_; }
  /// Names of the generalized coordinates in order ("flap", "lag", "torsion").
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  /// Index of a dof in q, or -1 when held.
  int dof_index(const std::string& name) const;

  /// Angles, rates and acceleration bias from the coordinates and the pitch input.
  BladeAngles angles(const DofVec& q, const DofVec& qd, const PitchInput& pitch) const;
  /// The rotations of `ang`, to be shared by every point evaluation of one instant.
  BladePose pose(const BladeAngles& ang) const;
  /// da/dq (3 x ndof), constant.
  const Jac3& angle_map() const { return A_; }

  /// Kinematics of the point at radius r (>= e) and chordwise offset y (over R, positive
  /// toward the leading edge) from the feathering axis. `frame` is the flap-lag frame
  /// (before pitch); the section frame is frame * Rx(pitch). With small_angle: p is the
  /// undeflected position, v and J first order, and `frame` the first-order flap-lag frame
  /// (chord axis y + zeta x, normal z - beta x) with span axis x.
  void point(double r, double y, const BladePose& pose, PointKinematics& out) const;

  /// Mass matrix and the generalized force of springs, dampers and inertial terms not
  /// proportional to q'': M q'' = f + Q_ext.
  void structural(const BladePose& pose, const DofVec& q, const DofVec& qd, DofMat& M,
                  DofVec& f) const;

  /// Sum over the blade of m * (inertial acceleration) and of p x m * acceleration, about
  /// the hub center, rotating frame, for given q'' (force summation of root loads). With
  /// small_angle the force is first order and the moment about the hinge is the generalized
  /// inertial force along the undeflected axes (flap -y, lag -z, pitch x).
  void inertial_resultant(const BladePose& pose, const DofVec& qdd, Vec3& force,
                          Vec3& moment) const;

  /// In-vacuo mass, velocity and stiffness matrices about (q, q') at the pitch input, moving
  /// with the free acceleration (StructuralMatrices.hpp), analytic for both models: exact
  /// kinematics from the derivatives of T = Ry(-beta) Rz(-zeta) Rx(theta) up to third order,
  /// small_angle from its Taylor coefficients; springs with the pitch derivatives of the
  /// Ormiston-Hodges matrix. Always available (the family's member returns an optional).
  StructuralMatrices linearize(const DofVec& q, const DofVec& qd, const PitchInput& pitch) const;

  /// Spring constants (per unit angle, over I_beta Omega^2): flap, lag, torsion.
  const std::array<double, 3>& springs() const { return spring_; }

  /// Flap-lag stiffness at root pitch theta and its derivative in theta (over I_beta Omega^2
  /// per rad^2): the spring energy is (1/2) u^T K(theta) u, u = (beta - precone, zeta).
  struct SpringMatrix {
    Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
    Eigen::Matrix2d dK = Eigen::Matrix2d::Zero();
  };
  /// Ormiston and Hodges' springs in series: hub flexibility (1 - R) D^-1 inboard of the
  /// pitch bearing and blade flexibility R T(theta)^T D^-1 T(theta) outboard, with D the flap
  /// and lag springs and R = flap_lag_coupling.
  SpringMatrix spring_matrix(double theta) const;

  /// Small-angle inertial generalized force in angle space (flap, lag, pitch), the
  /// second-order Taylor polynomial in (a, a', a'') of the exact one about a = 0; `mass`
  /// (when non-null) receives its a''-coefficient M0 + M1[a].
  Vec3 small_angle_inertia(const Vec3& a, const Vec3& rate, const Vec3& accel, Mat3* mass) const;
  /// Generalized inertia at zero deflection of each angle (flap, lag, pitch).
  const std::array<double, 3>& angle_inertia() const { return inertia0_; }
  /// Blade mass outboard of the hinge (over I_beta / R^2) and its first moment about the
  /// hub center (over I_beta / R).
  double mass() const { return mass_; }

 private:
  struct MassPoint {
    double s, y, m;               ///< span from hinge, chord offset, mass
    double cos_twist, sin_twist;  ///< of the local twist angle
  };
  /// Position, dp/da (columns), second-derivative contraction with the angle rates, and the
  /// section frame of the point at span s (from the hinge), chord offset y.
  void exact_point(const BladePose& pose, double s, double y, double cos_twist, double sin_twist,
                   Vec3& p, Mat3& Pa, Vec3& hess_rate, Mat3& section) const;
  Vec3 spring_force(const Vec3& a) const;  ///< -dV/da in angle space
  /// d(spring_force)/da (3 x 3, angle space), with the second pitch derivative of K(theta).
  Mat3 spring_force_jacobian(const Vec3& a) const;
  /// Angle-space derivatives of the inertial generalized force g(a, a', a'') (M q'' - f =
  /// A^T g - springs - dampers): d/da'' (mass), d/da', d/da at the given angles and rates.
  void inertia_jacobians(const BladePose& pose, const Vec3& accel, Mat3& dg_dacc, Mat3& dg_drate,
                         Mat3& dg_da) const;

  RigidBladeParams params_;
  int ndof_ = 0;
  std::vector<std::string> dof_names_;
  Jac3 A_;
  std::array<int, 3> index_{-1, -1, -1};  ///< position in q of flap, lag, torsion
  std::vector<MassPoint> mass_points_;
  std::array<double, 3> spring_{0, 0, 0};
  std::array<double, 3> inertia0_{0, 0, 0};
  std::array<double, 3> damper_{0, 0, 0};
  double mass_ = 0.0;
  // Taylor coefficients of the inertial generalized force about a = 0 in angle space
  // (small_angle_inertia; M0 and K0 also size the springs). M1_[j](k, l): d M_kl / d a_j;
  // G_[k](l, m): rate-rate term; C1_[j](k, l): d C_kl / d a_j; F2_[k](l, m): angle-angle term.
  Mat3 M0_ = Mat3::Zero(), C0_ = Mat3::Zero(), K0_ = Mat3::Zero();
  Vec3 F0_ = Vec3::Zero();
  std::array<Mat3, 3> M1_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  std::array<Mat3, 3> G_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  std::array<Mat3, 3> C1_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  std::array<Mat3, 3> F2_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
};

}  // namespace rotorsweep::structure
