#include "engine/aero/LeishmanBeddoes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorsweep::aero {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMinF = 1e-6;  ///< f'' floor where sqrt f'' is differentiated
}  // namespace

LeishmanBeddoes::LeishmanBeddoes(const LeishmanBeddoesParams& p) : p_(p) {
  const double M = p_.mach;
  if (!(M > 0.0 && M < 1.0))
    throw std::invalid_argument("Leishman-Beddoes: Mach must be in (0, 1)");
  beta2_ = 1.0 - M * M;
  cna_ = p_.lift_slope > 0.0 ? p_.lift_slope : 2.0 * kPi / std::sqrt(beta2_);
  const double ab = p_.A1 * p_.b1 + p_.A2 * p_.b2;
  const double k_alpha = 0.75 / ((1.0 - M) + kPi * beta2_ * M * M * ab);
  const double k_q = 0.75 / ((1.0 - M) + 2.0 * kPi * beta2_ * M * M * ab);
  t_alpha_ = 2.0 * M * k_alpha;  // K_alpha T_I in semichords (T_I = c / a)
  t_q_ = 2.0 * M * k_q;
}

double LeishmanBeddoes::separation(double alpha) const {
  const double a = std::abs(alpha);
  if (a <= p_.alpha1) return 1.0 - 0.3 * std::exp((a - p_.alpha1) / p_.S1);
  return 0.04 + 0.66 * std::exp((p_.alpha1 - a) / p_.S2);
}

double LeishmanBeddoes::static_normal(double alpha) const {
  const double r = 0.5 * (1.0 + std::sqrt(separation(alpha)));
  return cna_ * r * r * (alpha - p_.alpha0);
}

double LeishmanBeddoes::circulatory_indicial(double s) const {
  return 1.0 - p_.A1 * std::exp(-p_.b1 * beta2_ * s) - p_.A2 * std::exp(-p_.b2 * beta2_ * s);
}

double LeishmanBeddoes::impulsive_indicial(double s) const {
  return 4.0 / p_.mach * std::exp(-s / t_alpha_);
}

void LeishmanBeddoes::derivative(const SectionMotion& m, const double* x, int mode,
                                 double* xd) const {
  const double M = p_.mach;
  const double aq = m.alpha + m.w + m.dalpha;
  const double daq = m.dalpha + m.dw + m.ddalpha;
  const double q = 2.0 * m.dalpha;
  xd[0] = p_.b1 * beta2_ * (p_.A1 * aq - x[0]);
  xd[1] = p_.b2 * beta2_ * (p_.A2 * aq - x[1]);
  xd[2] = (m.alpha + m.w - x[2]) / t_alpha_;
  xd[3] = (q - x[3]) / t_q_;
  const double aE = (1.0 - p_.A1 - p_.A2) * aq + x[0] + x[1];
  const double cnc = cna_ * (aE - p_.alpha0);
  const double cni = 4.0 / M * (m.alpha + m.w - x[2]) + (q - x[3]) / M;
  xd[4] = (cnc + cni - x[4]) / p_.Tp;
  const double af = x[4] / cna_ + p_.alpha0;
  const double tf = mode == 2 ? 0.5 * p_.Tf : p_.Tf;
  xd[5] = (separation(af) - x[5]) / tf;
  const double f = std::max(x[5], kMinF), sf = std::sqrt(f);
  const double kn = 0.25 * (1.0 + sf) * (1.0 + sf);
  const double dkn = 0.25 * (1.0 + sf) / sf * xd[5];
  const double daE = (1.0 - p_.A1 - p_.A2) * daq + xd[0] + xd[1];
  const double dcv = cna_ * (daE * (1.0 - kn) - (aE - p_.alpha0) * dkn);
  const double tv = mode == 1 ? p_.Tv : 0.5 * p_.Tv;
  xd[6] = (mode == 1 ? dcv : 0.0) - x[6] / tv;
  xd[7] = mode == 0 ? 0.0 : 1.0;
}

SectionCoefficients LeishmanBeddoes::loads(const SectionMotion& m, const double* x,
                                           int /*mode*/) const {
  const double M = p_.mach;
  const double aq = m.alpha + m.w + m.dalpha;
  const double q = 2.0 * m.dalpha;
  const double aE = (1.0 - p_.A1 - p_.A2) * aq + x[0] + x[1];
  const double cnc = cna_ * (aE - p_.alpha0);
  const double cni_a = 4.0 / M * (m.alpha + m.w - x[2]);
  const double cni_q = (q - x[3]) / M;
  const double f = std::max(x[5], 0.0), sf = std::sqrt(f);
  const double kn = 0.25 * (1.0 + sf) * (1.0 + sf);
  SectionCoefficients c;
  c.Cn = cna_ * kn * (aE - p_.alpha0) + cni_a + cni_q + x[6];
  c.Cc = p_.eta * cna_ * aE * aE * sf;
  const double tau = std::min(x[7], p_.Tvl);
  const double xcp = 0.25 * (1.0 - std::cos(kPi * tau / p_.Tvl));
  c.Cm = p_.cm0 + (p_.K0 + p_.K1 * (1.0 - f) + p_.K2 * std::sin(kPi * f * f)) * cnc - xcp * x[6] -
         0.25 * cni_a - 7.0 / (12.0 * M) * (q - x[3]);
  const double ca = std::cos(m.alpha), sa = std::sin(m.alpha);
  c.Cl = c.Cn * ca + c.Cc * sa;
  c.Cd = c.Cn * sa - c.Cc * ca + p_.cd0;
  return c;
}

void LeishmanBeddoes::events(const SectionMotion&, const double* x, int mode, double* g) const {
  g[0] = std::abs(x[4]) - p_.CN1;
  g[1] = mode == 1 ? x[7] - p_.Tvl : -1.0;
}

int LeishmanBeddoes::on_event(const SectionMotion&, double* x, int mode,
                              const int* triggered) const {
  if (triggered[0] == +1 && mode == 0) {
    x[7] = 0.0;
    return 1;
  }
  if (triggered[0] == -1) return 0;
  if (triggered[1] == +1 && mode == 1) return 2;
  return mode;
}

void LeishmanBeddoes::steady_state(double alpha, double* x) const {
  x[0] = p_.A1 * alpha;
  x[1] = p_.A2 * alpha;
  x[2] = alpha;
  x[3] = 0.0;
  x[4] = cna_ * (alpha - p_.alpha0);
  x[5] = separation(alpha);
  x[6] = 0.0;
  x[7] = 0.0;
}

int LeishmanBeddoes::initial_mode(const double* x) const {
  return std::abs(x[4]) >= p_.CN1 ? 2 : 0;
}

}  // namespace rotorsweep::aero
