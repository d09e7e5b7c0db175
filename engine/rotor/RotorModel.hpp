#pragma once
/// \file RotorModel.hpp
/// Assembly of blades, section aerodynamics and inflow into one first-order system.
///
/// State layout (offsets fixed at construction): for each simulated blade m, its
/// coordinates q then their rates q'; then the aerodynamic states of every station of every
/// blade; then the inflow states (none for the algebraic models of this version). Blade m
/// sits at azimuth psi_m = psi + 2 pi m / N.

#include <memory>
#include <vector>

#include "engine/aero/QuasiSteady.hpp"
#include "engine/core/OdeSystem.hpp"
#include "engine/inflow/AlgebraicInflow.hpp"
#include "engine/rotor/BladeLoads.hpp"
#include "engine/rotor/RotorConfig.hpp"
#include "engine/structure/RigidBlade.hpp"

namespace rotorsweep::rotor {

class RotorModel final : public OdeSystem {
 public:
  explicit RotorModel(const RotorConfig& config);

  int size() const override { return size_; }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override;
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override;
  std::unique_ptr<OdeSystem> clone() const override;

  const RotorConfig& config() const { return config_; }
  const structure::RigidBlade& blade() const { return blade_; }
  const inflow::AlgebraicInflow& inflow() const { return inflow_; }
  const RotorInputs& inputs() const { return inputs_; }
  void set_inputs(const RotorInputs& inputs) { inputs_ = inputs; }

  /// Quantities whose azimuthal means give the trim residuals without sampling: the
  /// reference blade's aerodynamic force along the shaft (Fz) and moment about it (Mz), over
  /// I_beta Omega^2 / R and I_beta Omega^2, and beta, beta cos psi, beta sin psi (rad).
  struct Observed {
    double Fz = 0.0, Mz = 0.0, beta = 0.0, beta_cos = 0.0, beta_sin = 0.0;
  };
  /// rhs() that also returns the observed quantities at (psi, x).
  int rhs_observed(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot, Observed& obs);

  /// Blade pitch (controls + excitation) at blade azimuth psi_m.
  structure::PitchInput pitch_input(double psi_m) const;
  /// The same with cos psi_m and sin psi_m already known.
  structure::PitchInput pitch_input(double psi_m, double cos_psi, double sin_psi) const;
  /// Loads blade `m` (simulated) puts on the hub at azimuth psi, state x.
  BladeLoads blade_loads(double psi, const Eigen::VectorXd& x, int m) const;
  /// Offset of blade m's coordinates in the state vector.
  int blade_offset(int m) const { return m * 2 * ndof_; }
  int num_dofs() const { return ndof_; }
  /// Coefficient factor sigma a / gamma (blade force over I_beta Omega^2 / R -> C per blade).
  double coefficient_factor() const;

 private:
  /// rhs() of every simulated blade; fills `obs` (reference blade) when non-null.
  int evaluate(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot, Observed* obs);
  struct Station {
    double r, weight;
    bool lifting;
  };
  /// Mass matrix and right side of blade m: M q'' = f. Also returns aero loads per station
  /// through `loads` when non-null.
  void blade_equations(double psi_m, const structure::DofVec& q, const structure::DofVec& qd,
                       structure::DofMat& M, structure::DofVec& f,
                       std::vector<aero::SectionLoads>* loads,
                       std::vector<structure::PointKinematics>* kin, Observed* obs = nullptr) const;

  RotorConfig config_;
  structure::RigidBlade blade_;
  aero::QuasiSteady section_;
  inflow::AlgebraicInflow inflow_;
  RotorInputs inputs_;
  std::vector<Station> stations_;
  std::vector<StateInfo> states_;
  int ndof_ = 0;
  int size_ = 0;
};

}  // namespace rotorsweep::rotor
