#pragma once
/// \file RotorOde.hpp
/// A RotorModel with fixed inputs seen as an OdeSystem (for CVODE, Floquet and the other
/// analyses on OdeSystem). Holds the model by shared pointer (immutable, shared by every
/// copy), its inputs and its own workspace; clone() copies the inputs and makes a new
/// workspace, so copies run on different threads.
///
/// Switching events: the section model's (RotorModel::events), forwarded to CVODE's root
/// finding; the discrete mode is the workspace's station modes (RotorWorkspace::modes, all 0
/// at construction; RotorModel::initial_modes picks modes consistent with a state), copied by
/// clone().

#include <memory>

#include "engine/core/OdeSystem.hpp"
#include "engine/rotor/RotorModel.hpp"

namespace rotorsweep::rotor {

class RotorOde final : public OdeSystem {
 public:
  RotorOde(std::shared_ptr<const RotorModel> model, const RotorInputs& inputs)
      : model_(std::move(model)), inputs_(inputs), ws_(model_->workspace()) {}

  int size() const override { return model_->size(); }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    return model_->rhs(psi, x, inputs_, xdot, ws_);
  }
  const std::vector<StateInfo>& states() const override { return model_->states(); }
  double period() const override { return model_->period(inputs_); }
  std::unique_ptr<OdeSystem> clone() const override {
    auto c = std::make_unique<RotorOde>(model_, inputs_);
    c->ws_.modes = ws_.modes;
    return c;
  }

  int num_events() const override { return model_->num_events(); }
  int event_direction(int i) const override { return model_->event_direction(i); }
  int events(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    return model_->events(psi, x, inputs_, g, ws_);
  }
  bool on_event(double psi, Eigen::VectorXd& x, const std::vector<int>& triggered) override {
    return model_->on_event(psi, x, inputs_, triggered, ws_);
  }
  std::vector<int> mode() const override { return ws_.modes; }
  void set_mode(const std::vector<int>& m) override { ws_.modes = m; }
  /// Sets the modes consistent with the state x at psi (RotorModel::initial_modes).
  void set_initial_modes(double psi, const Eigen::VectorXd& x) {
    model_->initial_modes(psi, x, inputs_, ws_);
  }

  const RotorModel& model() const { return *model_; }
  const RotorInputs& inputs() const { return inputs_; }

 private:
  std::shared_ptr<const RotorModel> model_;
  RotorInputs inputs_;
  RotorWorkspace ws_;
};

}  // namespace rotorsweep::rotor
