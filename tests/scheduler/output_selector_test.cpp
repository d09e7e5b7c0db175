/// \file output_selector_test.cpp
/// Output selectors in C++ (the SQL form is checked against it in the store tests).

#include <gtest/gtest.h>

#include "scheduler/OutputSelector.hpp"

namespace rotorsweep::sched {
namespace {

using nlohmann::json;

const json kResult = json::parse(R"({
  "damping": {"modes": [{"label": "flap1", "sigma": -0.4},
                        {"label": "lag1", "sigma": -0.02, "order": 2},
                        {"label": "lag1", "sigma": 99}]},
  "trim": {"controls_deg": {"theta0": 8.5}, "ok": true},
  "a/b": {"~c": 3},
  "list": [10, 20, 30]
})");

TEST(OutputSelector, MembersIndicesAndFilters) {
  EXPECT_EQ(OutputSelector("/damping/modes/label=lag1/sigma").evaluate(kResult), -0.02);
  EXPECT_EQ(OutputSelector("/damping/modes/order=2.0/label").evaluate(kResult), "lag1");
  EXPECT_EQ(OutputSelector("/trim/controls_deg/theta0").evaluate(kResult), 8.5);
  EXPECT_EQ(OutputSelector("/list/1").evaluate(kResult), 20);
  EXPECT_EQ(OutputSelector("/a~1b/~0c").evaluate(kResult), 3);
  EXPECT_EQ(OutputSelector("/damping/modes/0/label").evaluate(kResult), "flap1");
}

TEST(OutputSelector, NoMatchIsNull) {
  EXPECT_TRUE(OutputSelector("/damping/modes/label=torsion1/sigma").evaluate(kResult).is_null());
  EXPECT_TRUE(OutputSelector("/trim/nothing").evaluate(kResult).is_null());
  EXPECT_TRUE(OutputSelector("/list/7").evaluate(kResult).is_null());
  EXPECT_TRUE(OutputSelector("/trim/ok/deeper").evaluate(kResult).is_null());
}

TEST(OutputSelector, BadSyntaxThrows) {
  EXPECT_THROW(OutputSelector("damping"), std::invalid_argument);
  EXPECT_THROW(OutputSelector("/a~2"), std::invalid_argument);
  EXPECT_THROW(OutputSelector("/modes/=x"), std::invalid_argument);
}

}  // namespace
}  // namespace rotorsweep::sched
