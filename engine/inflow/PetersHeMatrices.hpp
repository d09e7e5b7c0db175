#pragma once
/// \file PetersHeMatrices.hpp
/// Closed forms of the Peters-He generalized dynamic wake (Peters & He, J. Aircraft 32(2),
/// 1995; He, PhD thesis, Georgia Tech 1989; REFERENCE section 6): the optimum radial
/// truncation, the radial shape functions phi_n^m(r), the apparent masses K_n^m and the
/// coupling coefficients Gamma_jn^rm and gain matrices L^c(X), L^s(X), X = tan(chi / 2).
///
/// Inflow lambda_i(r, psi) = sum_m sum_n phi_n^m(r) (alpha_n^m cos m psi + beta_n^m sin m psi).
/// The phi_n^m are orthonormal with the weight nu r dr on [0, 1], nu = sqrt(1 - r^2)
/// (phi_n^m = Pbar_n^m(nu) / nu with the normalized associated Legendre functions), so the
/// pressure Delta p = sum tau_n^m nu phi_n^m cos m psi (over rho Omega^2 R^2) has the
/// coefficients tau_n^0 = (1 / 2 pi) sum_q int L_q phi_n^0 dr and tau_n^m = (1 / pi) sum_q
/// int L_q phi_n^m cos m psi_q dr (L_q the lift per length of blade q over rho Omega^2 R^3),
/// which are seed 004's definitions. In axial flow the Galerkin projection of the local
/// momentum balance w = Delta p / (2 V) on the shapes with the weight nu gives
/// alpha = L (tau / 2) / V with L_jn = int nu^2 phi_j phi_n r dr = Gamma_jn (tested):
/// the equations are K alpha' + V L^-1 alpha = tau / 2 (seed 004, Eqs. 19-21).

#include <Eigen/Dense>
#include <vector>

namespace rotorsweep::inflow {

/// One state of the expansion: harmonic m, radial index n (n - m odd), cosine or sine.
struct WakeTerm {
  int m = 0;
  int n = 1;
  bool sine = false;
};

/// n!! for n >= -1 ((-1)!! = 0!! = 1).
double double_factorial(int n);
/// H_n^m = (n + m - 1)!! (n - m - 1)!! / ((n + m)!! (n - m)!!).
double peters_he_H(int n, int m);
/// phi_n^m(r) = sqrt((2n + 1) H_n^m) sum_{q = m, m + 2, ..., n - 1} r^q (-1)^((q - m) / 2)
/// (n + q)!! / ((q - m)!! (q + m)!! (n - q - 1)!!).
double peters_he_shape(int n, int m, double r);
/// Apparent mass K_n^m = (2 / pi) H_n^m.
double peters_he_K(int n, int m);
/// Gamma_jn^rm (row harmonic r, radial j; column harmonic m, radial n).
double peters_he_Gamma(int r, int j, int m, int n);

/// The optimum truncation at highest harmonic M: m = 0..M, n = m + 1, m + 3, ... <= M + 1,
/// cosine terms for every m and sine terms for m >= 1, ordered by m, then n, cosine before
/// sine: (M + 1)(M + 2) / 2 states.
std::vector<WakeTerm> peters_he_terms(int M);

/// The gain matrix over `terms` (rows and columns in that order) for X = tan(chi / 2):
/// cosine-cosine entries L^c, sine-sine entries L^s, zero between cosine and sine:
///   L^c_jn^0m = X^m Gamma_jn^0m,
///   L^c_jn^rm = [X^|m - r| + (-1)^l X^|m + r|] Gamma_jn^rm (r >= 1), l = min(r, m),
///   L^s_jn^rm = [X^|m - r| - (-1)^l X^|m + r|] Gamma_jn^rm.
Eigen::MatrixXd peters_he_gain(const std::vector<WakeTerm>& terms, double X);

}  // namespace rotorsweep::inflow
