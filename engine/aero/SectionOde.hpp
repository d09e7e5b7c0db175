#pragma once
/// \file SectionOde.hpp
/// A 2-D Leishman-Beddoes section under prescribed motion as an OdeSystem in s = 2 V t / c
/// (the OdeSystem's "azimuth" is s here), with the model's switching events and its mode,
/// so that CVODE stops at every switch.

#include <memory>
#include <vector>

#include "engine/aero/LeishmanBeddoes.hpp"
#include "engine/aero/SectionMotionSpec.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::aero {

class SectionOde final : public OdeSystem {
 public:
  SectionOde(const LeishmanBeddoes& model, const SectionMotionSpec& motion)
      : model_(model), motion_(motion) {
    const char* names[] = {"x1", "x2", "x3", "x4", "cn_prime", "f2", "cn_vortex", "tau_v"};
    const double scales[] = {0.1, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < LeishmanBeddoes::kStates; ++i) {
      StateInfo s = make_state_info(names[i], "aero", false, -1, scales[i]);
      s.component = "aero";
      states_.push_back(s);
    }
  }
  int size() const override { return LeishmanBeddoes::kStates; }
  int rhs(double s, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    model_.derivative(motion_.at(s), x.data(), mode_, xdot.data());
    return 0;
  }
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override { return motion_.period(); }
  std::unique_ptr<OdeSystem> clone() const override { return std::make_unique<SectionOde>(*this); }
  int num_events() const override { return LeishmanBeddoes::kEvents; }
  int event_direction(int i) const override { return model_.event_direction(i); }
  int events(double s, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    model_.events(motion_.at(s), x.data(), mode_, g.data());
    return 0;
  }
  bool on_event(double s, Eigen::VectorXd& x, const std::vector<int>& triggered) override {
    const Eigen::VectorXd before = x;
    mode_ = model_.on_event(motion_.at(s), x.data(), mode_, triggered.data());
    return x != before;
  }
  std::vector<int> mode() const override { return {mode_}; }
  void set_mode(const std::vector<int>& m) override { mode_ = m.at(0); }

  SectionCoefficients loads(double s, const Eigen::VectorXd& x) const {
    return model_.loads(motion_.at(s), x.data(), mode_);
  }
  const LeishmanBeddoes& model() const { return model_; }
  const SectionMotionSpec& motion() const { return motion_; }

 private:
  LeishmanBeddoes model_;
  SectionMotionSpec motion_;
  std::vector<StateInfo> states_;
  int mode_ = 0;
};

}  // namespace rotorsweep::aero
