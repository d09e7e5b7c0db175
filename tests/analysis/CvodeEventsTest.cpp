// CvodeIntegrator with switching events (CVODE root finding), on systems whose switching times
// are known in closed form: a bouncing ball, a relay with hysteresis, a harmonic oscillator
// crossing a level. These are validations against exact solutions, not engine-vs-engine checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/SpecError.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep {
namespace {

using testing::displacement;
using testing::kTwoPi;
using testing::rate;
using testing::TestSystem;

bool bit_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

/// Ball under gravity gr above a floor at h = 0, restitution e: states (h, v), h' = v,
/// v' = -gr; one falling-only event g = h, on which v -> -e v.
class BouncingBall : public TestSystem<BouncingBall> {
 public:
  BouncingBall(double gr, double e) : gr_(gr), e_(e) {
    states_ = {displacement("h", "flap"), rate("h", "flap")};
    period_ = 0.0;
  }
  int rhs(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = x[1];
    xdot[1] = -gr_;
    return 0;
  }
  int num_events() const override { return 1; }
  int event_direction(int) const override { return -1; }
  int events(double, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g[0] = x[0];
    return 0;
  }
  bool on_event(double, Eigen::VectorXd& x, const std::vector<int>& triggered) override {
    if (triggered[0] != -1) return false;
    x[1] = -e_ * x[1];
    return true;
  }
  double gr_, e_;
};

/// Relay with hysteresis: x' = u, u in {+1, -1} is the mode; u switches to -1 when x rises
/// through +a (event 0, rising only) and to +1 when x falls through -a (event 1, falling only).
class Relay : public TestSystem<Relay> {
 public:
  explicit Relay(double a) : a_(a) {
    states_ = {displacement("x", "flap")};
    period_ = 0.0;
  }
  int rhs(double, const Eigen::VectorXd&, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = u_;
    return 0;
  }
  int num_events() const override { return 2; }
  int event_direction(int i) const override { return i == 0 ? +1 : -1; }
  int events(double, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g[0] = x[0] - a_;
    g[1] = x[0] + a_;
    return 0;
  }
  bool on_event(double, Eigen::VectorXd&, const std::vector<int>& triggered) override {
    if (triggered[0] == +1) u_ = -1;
    if (triggered[1] == -1) u_ = +1;
    return false;
  }
  std::vector<int> mode() const override { return {u_}; }
  void set_mode(const std::vector<int>& m) override { u_ = m.at(0); }

  /// Exact x(t) from x(0) = 0, u(0) = +1: a triangle wave of amplitude a and period 4a.
  double exact(double t) const {
    const double s = std::fmod(t + a_, 4.0 * a_);  // s = 0 at x = -a rising
    return s <= 2.0 * a_ ? -a_ + s : 3.0 * a_ - s;
  }
  double a_;
  int u_ = +1;
};

/// x'' = -x, (x, x') = (cos psi, -sin psi) from (1, 0); event g = x - c with a selectable
/// direction filter; on_event changes nothing (a monitoring event).
class LevelCrossing : public TestSystem<LevelCrossing> {
 public:
  LevelCrossing(double c, int direction) : c_(c), direction_(direction) {
    states_ = {displacement("x", "flap"), rate("x", "flap")};
  }
  int rhs(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  }
  int num_events() const override { return with_events_ ? 1 : 0; }
  int event_direction(int) const override { return direction_; }
  int events(double, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g[0] = x[0] - c_;
    return fail_events_ ? 7 : 0;
  }
  double c_;
  int direction_;
  bool fail_events_ = false;
  bool with_events_ = true;
};

// Impacts of a ball dropped from h0 at rest: t_1 = sqrt(2 h0 / gr) with impact speed
// v_1 = gr t_1; each flight after impact k lasts 2 e^k v_1 / gr. Between impacts h is a
// quadratic in psi, but the first steps after each restart are of low order, so the state
// carries CVODE's local error: at most rtol |v| = 4e-10 in the speed per restart, which moves
// the next impact by 2 dv / gr < 1e-10; six restarts, < 1e-9 (measured: 1e-13 with Adams,
// exact for a quadratic from order 2, and 1.5e-10 with BDF). The final state carries the
// global error of about 200 steps at that local error: 1e-8.
TEST(CvodeEvents, BouncingBallImpactsAtClosedFormTimes) {
  for (const char* method : {"adams", "bdf"}) {
    SCOPED_TRACE(method);
    const double gr = 9.81, e = 0.8, h0 = 1.0;
    BouncingBall ball(gr, e);
    IntegratorOptions opt;
    opt.method = method;
    CvodeIntegrator integ(ball, opt);
    const double t1 = std::sqrt(2.0 * h0 / gr), v1 = gr * t1;
    std::vector<double> t_impact = {t1};
    for (int k = 1; k < 6; ++k)
      t_impact.push_back(t_impact.back() + 2.0 * std::pow(e, k) * v1 / gr);
    const double t_end = t_impact.back() + 0.5 * std::pow(e, 6) * v1 / gr;  // rising after the 6th
    const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(h0, 0.0), t_end);
    const auto& ev = integ.events_of_last_call();
    ASSERT_EQ(ev.size(), t_impact.size());
    for (std::size_t k = 0; k < ev.size(); ++k) {
      EXPECT_NEAR(ev[k].psi, t_impact[k], 1e-9) << k;
      EXPECT_EQ(ev[k].index, 0);
      EXPECT_EQ(ev[k].direction, -1);
    }
    // Half-way up after the 6th impact: speed e^6 v1 halved by gravity, height (3/8) v^2 / gr.
    const double v6 = std::pow(e, 6) * v1;
    EXPECT_NEAR(x[1], 0.5 * v6, 1e-8);
    EXPECT_NEAR(x[0], 0.375 * v6 * v6 / gr, 1e-8);
  }
}

// Outputs of integrate_sampled past impacts follow the closed-form piecewise parabola
// h(t) = v_k+ (t - t_k) - gr/2 (t - t_k)^2 with v_k+ = e^k v_1 (same error budget as above:
// the global error of the state, 1e-8).
TEST(CvodeEvents, SampledOutputsPastImpactsFollowThePiecewiseParabola) {
  const double gr = 9.81, e = 0.7, h0 = 2.0;
  BouncingBall ball(gr, e);
  CvodeIntegrator integ(ball);
  const double t1 = std::sqrt(2.0 * h0 / gr), v1 = gr * t1;
  auto exact = [&](double t) -> Eigen::Vector2d {
    if (t <= t1) return {h0 - 0.5 * gr * t * t, -gr * t};
    double tk = t1, vk = e * v1;
    while (t > tk + 2.0 * vk / gr) {
      tk += 2.0 * vk / gr;
      vk *= e;
    }
    const double s = t - tk;
    return {vk * s - 0.5 * gr * s * s, vk - gr * s};
  };
  std::vector<double> psi;
  for (int k = 0; k <= 40; ++k)
    psi.push_back(0.07 * k);  // to 2.8: four impacts (the fifth at 2.90)
  std::vector<Eigen::VectorXd> out;
  integ.integrate_sampled(0.0, Eigen::Vector2d(h0, 0.0), psi, out);
  EXPECT_EQ(integ.events_of_last_call().size(), 4u);
  for (std::size_t k = 0; k < psi.size(); ++k) {
    const Eigen::Vector2d x = exact(psi[k]);
    EXPECT_NEAR(out[k][0], x[0], 1e-8) << psi[k];
    EXPECT_NEAR(out[k][1], x[1], 1e-8) << psi[k];
  }
}

// Relay with hysteresis from x = 0, u = +1: switches at t_1 = a, then every 2a, alternately by
// event 0 rising (to u = -1) and event 1 falling (to u = +1). x is linear in t, which CVODE
// integrates exactly, so the only error is the root location: CVODE stops up to its root
// tolerance 100 uround (|t| + |h|) < 4e-13 past the switch (t < 17, h < 1.5), which delays the
// rest of the trajectory by twice that (up to the surface and back): 10 events give
// < 2 x 10 x 4e-13 = 8e-12 (measured 2.3e-12); 2e-11.
TEST(CvodeEvents, RelaySwitchesAtExactTimesAndCarriesItsMode) {
  const double a = 0.75;
  Relay relay(a);
  CvodeIntegrator integ(relay);
  const double t_end = 20.0 * a + 0.3;  // 10 switches (at a, 3a, ..., 19a)
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::VectorXd::Zero(1), t_end);
  const auto& ev = integ.events_of_last_call();
  ASSERT_EQ(ev.size(), 10u);
  for (std::size_t k = 0; k < ev.size(); ++k) {
    EXPECT_NEAR(ev[k].psi, a + 2.0 * a * static_cast<double>(k), 2e-11) << k;
    EXPECT_EQ(ev[k].index, k % 2 == 0 ? 0 : 1) << k;
    EXPECT_EQ(ev[k].direction, k % 2 == 0 ? +1 : -1) << k;
  }
  EXPECT_NEAR(x[0], relay.exact(t_end), 2e-11);
  EXPECT_EQ(relay.mode(), std::vector<int>{+1});  // after an even number of switches

  // Sampled outputs across the switches: the triangle wave.
  relay.set_mode({+1});
  std::vector<double> psi;
  for (int k = 0; k <= 50; ++k) psi.push_back(0.23 * k);
  std::vector<Eigen::VectorXd> out;
  integ.integrate_sampled(0.0, Eigen::VectorXd::Zero(1), psi, out);
  for (std::size_t k = 0; k < psi.size(); ++k)
    EXPECT_NEAR(out[k][0], relay.exact(psi[k]), 2e-11) << psi[k];

  // Consecutive calls continue one trajectory through the mode the system keeps.
  relay.set_mode({+1});
  Eigen::VectorXd xm = integ.integrate(0.0, Eigen::VectorXd::Zero(1), 2.0 * a);  // past 1 switch
  EXPECT_EQ(relay.mode(), std::vector<int>{-1});
  xm = integ.integrate(2.0 * a, xm, t_end);
  EXPECT_NEAR(xm[0], relay.exact(t_end), 2e-11);
}

// The same call from the same (psi0, x0, mode) gives identical bytes (states and events), also
// after an unrelated call in between.
TEST(CvodeEvents, RerunFromSameStateAndModeIsByteIdentical) {
  BouncingBall ball(9.81, 0.8);
  CvodeIntegrator integ(ball);
  const Eigen::Vector2d x0(1.0, 0.3);
  const Eigen::VectorXd a = integ.integrate(0.0, x0, 3.0);
  const std::vector<IntegratorEvent> ev_a = integ.events_of_last_call();
  integ.integrate(0.0, Eigen::Vector2d(5.0, 0.0), 1.7);
  const Eigen::VectorXd b = integ.integrate(0.0, x0, 3.0);
  const std::vector<IntegratorEvent>& ev_b = integ.events_of_last_call();
  EXPECT_TRUE(bit_equal(a, b));
  ASSERT_EQ(ev_a.size(), ev_b.size());
  ASSERT_GT(ev_a.size(), 3u);
  for (std::size_t k = 0; k < ev_a.size(); ++k) {
    EXPECT_EQ(std::memcmp(&ev_a[k].psi, &ev_b[k].psi, sizeof(double)), 0) << k;
    EXPECT_EQ(ev_a[k].index, ev_b[k].index);
    EXPECT_EQ(ev_a[k].direction, ev_b[k].direction);
  }

  Relay relay(0.5);
  CvodeIntegrator ri(relay);
  const std::vector<int> m0 = relay.mode();
  const Eigen::VectorXd r1 = ri.integrate(0.0, Eigen::VectorXd::Constant(1, 0.1), 7.3);
  relay.set_mode(m0);
  const Eigen::VectorXd r2 = ri.integrate(0.0, Eigen::VectorXd::Constant(1, 0.1), 7.3);
  EXPECT_TRUE(bit_equal(r1, r2));
  // A clone carries the mode: it continues as the original would.
  relay.set_mode({-1});
  auto copy = relay.clone();
  EXPECT_EQ(copy->mode(), std::vector<int>{-1});
}

// x = cos psi crosses c = 0.5 rising at psi = 2 pi k - acos(c) and falling at 2 pi k + acos(c).
// The trajectory is not polynomial, so the event times carry the global error of the
// integration (below 1e-9 over 3 revolutions at rtol 1e-10, as in CvodeIntegratorTest) over
// the crossing speed |x'| = sqrt(1 - c^2) = 0.87 (measured: < 7.4e-10); 1e-8 as there.
TEST(CvodeEvents, RisingOnlyFilterReportsOnlyRisingCrossings) {
  const double c = 0.5, ac = std::acos(c), t_end = 3.0 * kTwoPi;
  LevelCrossing rising(c, +1);
  CvodeIntegrator integ(rising);
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), t_end);
  const auto& ev = integ.events_of_last_call();
  ASSERT_EQ(ev.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(ev[k].psi, kTwoPi * static_cast<double>(k + 1) - ac, 1e-8) << k;
    EXPECT_EQ(ev[k].direction, +1);
  }
  EXPECT_NEAR(x[0], std::cos(t_end), 1e-8);  // exact: (cos, -sin)
  EXPECT_NEAR(x[1], -std::sin(t_end), 1e-8);
  // A monitoring event (no change of state or mode) does not restart CVODE: the steps are
  // those without events, so the result has the same bytes.
  LevelCrossing smooth(c, +1);
  smooth.with_events_ = false;
  CvodeIntegrator plain(smooth);
  EXPECT_TRUE(bit_equal(x, plain.integrate(0.0, Eigen::Vector2d(1.0, 0.0), t_end)));
  EXPECT_EQ(integ.steps(), plain.steps());

  // Without the filter both crossings, alternately falling and rising.
  LevelCrossing both(c, 0);
  CvodeIntegrator all(both);
  all.integrate(0.0, Eigen::Vector2d(1.0, 0.0), t_end);
  const auto& ev2 = all.events_of_last_call();
  ASSERT_EQ(ev2.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const double rev = kTwoPi * static_cast<double>(k / 2);
    const bool falling = k % 2 == 0;
    EXPECT_NEAR(ev2[k].psi, falling ? rev + ac : rev + kTwoPi - ac, 1e-8) << k;
    EXPECT_EQ(ev2[k].direction, falling ? -1 : +1) << k;
  }
}

// Directions are along the direction of integration: integrating backward from 2 pi to 0,
// x = cos psi - c rises (as psi decreases) only through psi = acos(c).
TEST(CvodeEvents, DirectionIsAlongTheIntegration) {
  const double c = 0.5;
  LevelCrossing rising(c, +1);
  CvodeIntegrator integ(rising);
  const Eigen::VectorXd x = integ.integrate(kTwoPi, Eigen::Vector2d(1.0, 0.0), 0.0);
  const auto& ev = integ.events_of_last_call();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_NEAR(ev[0].psi, std::acos(c), 1e-8);
  EXPECT_EQ(ev[0].direction, +1);
  EXPECT_NEAR(x[0], 1.0, 1e-8);
}

TEST(CvodeEvents, FailingEventFunctionRaisesPhysicsError) {
  LevelCrossing sys(0.5, 0);
  sys.fail_events_ = true;
  CvodeIntegrator integ(sys);
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 2.0);
    FAIL() << "no exception";
  } catch (const PhysicsError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CV_RTFUNC_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("OdeSystem::events returned 7"), std::string::npos) << what;
  }
  sys.fail_events_ = false;  // usable afterwards
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 2.0);
  EXPECT_NEAR(x[0], std::cos(2.0), 1e-9);
  EXPECT_EQ(integ.events_of_last_call().size(), 1u);  // falling through 0.5 at pi/3
}

// A system without events never sees root finding: no events recorded.
TEST(CvodeEvents, SmoothSystemRecordsNoEvents) {
  testing::DampedOscillator sys(1.0, 0.1);
  CvodeIntegrator integ(sys);
  integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 10.0);
  EXPECT_TRUE(integ.events_of_last_call().empty());
}

}  // namespace
}  // namespace rotorsweep
