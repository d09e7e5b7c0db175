#include "engine/structure/BeamFiniteElements.hpp"

#include <array>
#include <cmath>
#include <string>

#include "engine/core/GaussLegendre.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/structure/BeamShapeFunctions.hpp"

namespace rotorsweep::structure {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr int kElementDofs = 15;
constexpr int kNodeDofs = 6;      // u, v, v', w, w', phi
constexpr int kInteriorDofs = 3;  // u(1/3), u(2/3), phi(1/2)
// Integrands are polynomials of degree <= 8 in the element coordinate for linearly varying
// properties without twist (mass terms of the cubic Hermite and Lagrange shapes): 5 points
// are exact; 6 integrate the pretwist's trigonometric factors to roundoff for usual twists.
constexpr int kGaussPoints = 6;

enum Row {
  U = kRowU,
  V = kRowV,
  W = kRowW,
  Vp = kRowVp,
  Wp = kRowWp,
  PHI = kRowPhi,
  Up = kRowUp,
  Vpp = kRowVpp,
  Wpp = kRowWpp,
  PHIp = kRowPhip
};
using SectionMap = BeamSectionMap;
using LocalMat = Eigen::Matrix<double, kElementDofs, kElementDofs>;

SectionMap section_map(double xi, double h) { return beam_section_map(xi, h); }

/// Global indices of element e's local dofs (nodes first, then each element's interior).
std::array<int, kElementDofs> local_to_global(int e, int elements) {
  const int a = kNodeDofs * e, b = kNodeDofs * (e + 1);
  const int in = kNodeDofs * (elements + 1) + kInteriorDofs * e;
  return {a + 0, in + 0, in + 1, b + 0, a + 1, a + 2,  b + 1, b + 2,
          a + 3, a + 4,  b + 3,  b + 4, a + 5, in + 2, b + 5};
}

/// Mass points of a section: four of m/4 at (e_g +- d2, 0) and (e_g, +-d1) in the section's
/// (chord, normal) coordinates, which give its mass, first moment m e_g and second moments
/// m km2^2 (chordwise) and m km1^2 (flapwise) about the elastic axis exactly.
struct SectionPoint {
  double eta, zeta, m;
};
std::array<SectionPoint, 4> section_points(const BeamSection& s) {
  const double d2 = std::sqrt(std::max(0.0, 2.0 * (s.km2 * s.km2 - s.cg_offset * s.cg_offset)));
  const double d1 = std::sqrt(2.0) * s.km1;
  const double q = 0.25 * s.mass;
  return {SectionPoint{s.cg_offset + d2, 0.0, q}, SectionPoint{s.cg_offset - d2, 0.0, q},
          SectionPoint{s.cg_offset, d1, q}, SectionPoint{s.cg_offset, -d1, q}};
}

Mat3 rot_y(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}

const Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

/// The generators of the section rotations in their sequence: flap slope w' (Ry(-w')), lag
/// slope v' (Rz(v')), twist phi (Rx(phi)).
Vec3 generator(int a, const Vec3& v) {
  return a == 0 ? Vec3(-kY.cross(v)) : a == 1 ? Vec3(kZ.cross(v)) : Vec3(kX.cross(v));
}

void check_positive(double v, const char* field) {
  if (!(v > 0.0)) throw SpecError(std::string("/rotor/blade/") + field, "must be > 0");
}

}  // namespace

const char* field_name(BeamField f) {
  switch (f) {
    case BeamField::axial:
      return "axial";
    case BeamField::lag:
      return "lag";
    case BeamField::flap:
      return "flap";
    case BeamField::torsion:
      return "torsion";
  }
  return "";
}

BeamFiniteElements::BeamFiniteElements(const BeamParams& params) : params_(params) {
  const auto& p = params_;
  if (p.elements < 1) throw SpecError("/rotor/blade/elements", "must be at least 1");
  if (!(p.root >= 0.0 && p.root < 1.0))
    throw SpecError("/rotor/blade/hinge_offset", "must be in [0, 1)");
  const auto& pr = p.properties;
  if (pr.r.size() != pr.sections.size() || pr.r.empty())
    throw SpecError("/rotor/blade/stiffness/r", "needs one radius per section");
  for (size_t i = 0; i < pr.sections.size(); ++i) {
    const BeamSection& s = pr.sections[i];
    check_positive(s.EI_flap, "stiffness/EI_flap");
    check_positive(s.EI_lag, "stiffness/EI_lag");
    check_positive(s.GJ, "stiffness/GJ");
    check_positive(s.EA, "stiffness/EA");
    check_positive(s.mass, "inertia/mass");
    check_positive(s.km2, "inertia/km2");
    if (s.km1 < 0.0) throw SpecError("/rotor/blade/inertia/km1", "must be >= 0");
    if (s.kA < 0.0) throw SpecError("/rotor/blade/inertia/kA", "must be >= 0");
    if (std::abs(s.cg_offset) > s.km2)
      throw SpecError("/rotor/blade/inertia/cg_offset",
                      "must not exceed km2 (the chordwise radius of gyration about the axis)");
    if (i > 0 && !(pr.r[i] > pr.r[i - 1]))
      throw SpecError("/rotor/blade/stiffness/r", "must be increasing");
  }
  const int E = p.elements;
  total_ = kNodeDofs * (E + 1) + kInteriorDofs * E;
  field_.assign(total_, BeamField::axial);
  for (int e = 0; e < E; ++e) {
    const auto g = local_to_global(e, E);
    for (int i = 0; i < kElementDofs; ++i)
      field_[g[i]] = i < 4    ? BeamField::axial
                     : i < 8  ? BeamField::lag
                     : i < 12 ? BeamField::flap
                              : BeamField::torsion;
  }
  // Root conditions at node 0: u held; cantilever holds v, v', w, w'; a hinge frees the
  // slope; the twist is held unless the control system has a finite stiffness.
  const bool hinged = p.root_type == BeamRoot::hinged;
  const bool held[kNodeDofs] = {true,
                                true,
                                !(hinged && p.lag_hinge),
                                true,
                                !(hinged && p.flap_hinge),
                                !std::isfinite(p.control_stiffness)};
  const BeamFields& on = p.fields;
  auto active = [&on](BeamField f) {
    return f == BeamField::axial  ? on.axial
           : f == BeamField::lag  ? on.lag
           : f == BeamField::flap ? on.flap
                                  : on.torsion;
  };
  for (int i = 0; i < total_; ++i)
    if ((i >= kNodeDofs || !held[i]) && active(field_[i])) free_.push_back(i);
  if (free_.empty()) throw SpecError("/rotor/blade", "the beam has no free degree of freedom");
  assemble();
}

double BeamFiniteElements::centrifugal_density(double x) const {
  const auto& p = params_;
  const Mat3 Pc = rot_y(-p.precone);
  const BeamSection s = p.properties.at(x);
  const double th = p.pitch + p.twist * x, c = std::cos(th), sn = std::sin(th);
  double sum = 0.0;
  for (const auto& pt : section_points(s)) {
    const Vec3 rho(x - p.root, pt.eta * c - pt.zeta * sn, pt.eta * sn + pt.zeta * c);
    sum += pt.m * (p.root + (Pc * rho).x());
  }
  return p.rotation_speed * p.rotation_speed * Pc(0, 0) * sum;
}

double BeamFiniteElements::integrated_density(double a, double b) const {
  if (!(b > a)) return 0.0;
  const GaussRule g = gauss_legendre(8, a, b);
  double T = 0.0;
  for (size_t i = 0; i < g.nodes.size(); ++i) T += g.weights[i] * centrifugal_density(g.nodes[i]);
  return T;
}

double BeamFiniteElements::tension(double r) const {
  const auto& p = params_;
  const double h = (1.0 - p.root) / p.elements;
  const int e = std::min(p.elements - 1, std::max(0, int((r - p.root) / h)));
  return tension_at_node_[e + 1] + integrated_density(r, p.root + (e + 1) * h);
}

void BeamFiniteElements::assemble() {
  const auto& p = params_;
  const int E = p.elements;
  const double L = 1.0 - p.root, h = L / E;
  const double Om = p.rotation_speed;
  // Tension at the nodes, from the tip inward.
  tension_at_node_.assign(E + 1, 0.0);
  for (int e = E - 1; e >= 0; --e)
    tension_at_node_[e] =
        tension_at_node_[e + 1] + integrated_density(p.root + e * h, p.root + (e + 1) * h);

  // Assembled straight into the free dofs (slot -1: held by the root conditions).
  std::vector<int> slot(total_, -1);
  for (int i = 0; i < num_dofs(); ++i) slot[free_[i]] = i;
  const int n = num_dofs();
  M_.setZero(n, n);
  G_.setZero(n, n);
  K_.setZero(n, n);
  f0_.setZero(n);
  mtheta_.setZero(n);
  gtheta_.setZero(n);
  const Mat3 Pc = rot_y(-p.precone);
  const GaussRule rule = gauss_legendre(kGaussPoints, 0.0, 1.0);
  for (int e = 0; e < E; ++e) {
    LocalMat Me = LocalMat::Zero(), Ge = Me, Ke = Me;
    Eigen::Matrix<double, kElementDofs, 1> fe = Eigen::Matrix<double, kElementDofs, 1>::Zero();
    Eigen::Matrix<double, kElementDofs, 1> me = fe, ge = fe;
    for (int gp = 0; gp < kGaussPoints; ++gp) {
      const double xi = rule.nodes[gp], w = rule.weights[gp] * h;
      const double s_axis = (e + xi) * h, x = p.root + s_axis;
      const SectionMap S = section_map(xi, h);
      const BeamSection sec = p.properties.at(x);
      const double th = p.pitch + p.twist * x, c = std::cos(th), sn = std::sin(th);
      const double T = tension(x);
      // Elastic strain energy in the principal axes of the pitched section, the tension
      // center offset's extension-lag coupling, and the tension's bending and trapeze terms.
      const Eigen::Matrix<double, 1, kElementDofs> kf = c * S.row(Wpp) - sn * S.row(Vpp);
      const Eigen::Matrix<double, 1, kElementDofs> kl = c * S.row(Vpp) + sn * S.row(Wpp);
      Ke.noalias() +=
          w *
          (sec.EA * S.row(Up).transpose() * S.row(Up) + sec.EI_flap * kf.transpose() * kf +
           sec.EI_lag * kl.transpose() * kl +
           (sec.GJ + T * sec.kA * sec.kA) * S.row(PHIp).transpose() * S.row(PHIp) -
           sec.EA * sec.tension_offset * (S.row(Up).transpose() * kl + kl.transpose() * S.row(Up)) +
           T * (S.row(Vp).transpose() * S.row(Vp) + S.row(Wp).transpose() * S.row(Wp)));
      // Inertia of the mass points: mass, Coriolis and centrifugal stiffness.
      Eigen::Matrix<double, 3, kElementDofs> SA;
      SA << S.row(Wp), S.row(Vp), S.row(PHI);
      for (const auto& pt : section_points(sec)) {
        const Vec3 rho(0.0, pt.eta * c - pt.zeta * sn, pt.eta * sn + pt.zeta * c);
        Eigen::Matrix<double, 3, kElementDofs> d1;
        d1.row(0) = S.row(U) - rho.y() * S.row(Vp) - rho.z() * S.row(Wp);
        d1.row(1) = S.row(V) - rho.z() * S.row(PHI);
        d1.row(2) = S.row(W) + rho.y() * S.row(PHI);
        const Eigen::Matrix<double, 3, kElementDofs> J = Pc * d1;
        const Vec3 p0 = p.root * kX + Pc * (Vec3(s_axis, 0.0, 0.0) + rho);
        Mat3 C;  // p0 . P . (second-order position) per pair of section angles
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const int lo = std::min(a, b), hi = std::max(a, b);
            const Vec3 q = Pc * generator(lo, generator(hi, rho));
            C(a, b) = p0.x() * q.x() + p0.y() * q.y();
          }
        Eigen::Matrix<double, 3, kElementDofs> zJ;
        for (int k = 0; k < kElementDofs; ++k) zJ.col(k) = kZ.cross(Vec3(J.col(k)));
        Eigen::Matrix<double, 3, kElementDofs> PJ = J;
        PJ.row(2).setZero();
        const double wm = w * pt.m;
        Me.noalias() += wm * J.transpose() * J;
        Ge.noalias() += 2.0 * Om * wm * J.transpose() * zJ;
        Ke.noalias() -= Om * Om * wm * (PJ.transpose() * PJ + SA.transpose() * C * SA);
        // Zeroth-order centrifugal force and the prescribed pitch rotation's couplings.
        const Vec3 Pp0(p0.x(), p0.y(), 0.0);
        const Vec3 Jth = Pc * Vec3(0.0, -rho.z(), rho.y());
        fe.noalias() += Om * Om * wm * J.transpose() * Pp0;
        me.noalias() += wm * J.transpose() * Jth;
        ge.noalias() += 2.0 * Om * wm * J.transpose() * kZ.cross(Jth);
      }
    }
    const auto g = local_to_global(e, E);
    for (int i = 0; i < kElementDofs; ++i) {
      const int a = slot[g[i]];
      if (a < 0) continue;
      f0_(a) += fe(i);
      mtheta_(a) += me(i);
      gtheta_(a) += ge(i);
      for (int j = 0; j < kElementDofs; ++j) {
        const int b = slot[g[j]];
        if (b < 0) continue;
        M_(a, b) += Me(i, j);
        G_(a, b) += Ge(i, j);
        K_(a, b) += Ke(i, j);
      }
    }
  }
  // Root springs: hinges' slopes and the control system's twist.
  const bool hinged = p.root_type == BeamRoot::hinged;
  auto spring = [&](int dof, double k) {
    if (slot[dof] >= 0) K_(slot[dof], slot[dof]) += k;
  };
  if (hinged && p.lag_hinge) spring(2, p.lag_hinge_spring);
  if (hinged && p.flap_hinge) spring(4, p.flap_hinge_spring);
  if (std::isfinite(p.control_stiffness)) spring(5, p.control_stiffness);
  // Symmetric to roundoff by construction; make it exact for the eigensolver (in place: no
  // temporaries of the full matrices).
  for (Eigen::MatrixXd* A : {&M_, &K_})
    for (int j = 0; j < n; ++j)
      for (int i = j + 1; i < n; ++i) (*A)(i, j) = (*A)(j, i) = 0.5 * ((*A)(i, j) + (*A)(j, i));
}

Eigen::Matrix<double, 6, 1> BeamFiniteElements::deflection(const Eigen::VectorXd& x_free,
                                                           double r) const {
  const auto& p = params_;
  const double h = (1.0 - p.root) / p.elements;
  const int e = std::min(p.elements - 1, std::max(0, int((r - p.root) / h)));
  const double xi = (r - p.root) / h - e;
  Eigen::VectorXd all = Eigen::VectorXd::Zero(total_);
  for (int i = 0; i < num_dofs(); ++i) all(free_[i]) = x_free(i);
  const auto g = local_to_global(e, p.elements);
  Eigen::Matrix<double, kElementDofs, 1> loc;
  for (int i = 0; i < kElementDofs; ++i) loc(i) = all(g[i]);
  const SectionMap S = section_map(xi, h);
  const Eigen::Matrix<double, kBeamRows, 1> q = S * loc;
  Eigen::Matrix<double, 6, 1> out;
  out << q(U), q(V), q(W), q(Vp), q(Wp), q(PHI);
  return out;
}

std::vector<Eigen::MatrixXd> BeamFiniteElements::element_coefficients(
    const Eigen::MatrixXd& X) const {
  const int E = params_.elements;
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(total_, X.cols());
  for (int i = 0; i < num_dofs(); ++i) all.row(free_[i]) = X.row(i);
  std::vector<Eigen::MatrixXd> out(E);
  for (int e = 0; e < E; ++e) {
    const auto g = local_to_global(e, E);
    out[e].resize(kElementDofs, X.cols());
    for (int i = 0; i < kElementDofs; ++i) out[e].row(i) = all.row(g[i]);
  }
  return out;
}

Eigen::Matrix<double, 10, Eigen::Dynamic> BeamFiniteElements::section_rows(const Eigen::MatrixXd& X,
                                                                           double r) const {
  const auto& p = params_;
  const double h = (1.0 - p.root) / p.elements;
  const int e = std::min(p.elements - 1, std::max(0, int((r - p.root) / h)));
  const double xi = (r - p.root) / h - e;
  Eigen::MatrixXd loc(kElementDofs, X.cols());
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(total_, X.cols());
  for (int i = 0; i < num_dofs(); ++i) all.row(free_[i]) = X.row(i);
  const auto g = local_to_global(e, p.elements);
  for (int i = 0; i < kElementDofs; ++i) loc.row(i) = all.row(g[i]);
  return section_map(xi, h) * loc;
}

}  // namespace rotorsweep::structure
