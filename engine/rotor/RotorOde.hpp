#pragma once
/// \file RotorOde.hpp
/// A RotorModel with fixed inputs seen as an OdeSystem (for CVODE, Floquet and the other
/// analyses on OdeSystem). Holds the model by shared pointer (immutable, shared by every
/// copy), its inputs and its own workspace; clone() copies the inputs and makes a new
/// workspace, so copies run on different threads.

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
    return std::make_unique<RotorOde>(model_, inputs_);
  }

  const RotorModel& model() const { return *model_; }
  const RotorInputs& inputs() const { return inputs_; }

 private:
  std::shared_ptr<const RotorModel> model_;
  RotorInputs inputs_;
  RotorWorkspace ws_;
};

}  // namespace rotorsweep::rotor
