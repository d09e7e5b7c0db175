/// \file FigureChecks.cpp
#include "scheduler/FigureChecks.hpp"

#include <cmath>

#include "scheduler/FigureRender.hpp"

namespace rotorsweep::sched {
namespace {

double axis_number(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return std::nan("");
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return figure_number(v.get<double>());
  return v.dump();
}

}  // namespace

const char* outcome_text(CheckOutcome outcome) {
  switch (outcome) {
    case CheckOutcome::pass:
      return "pass";
    case CheckOutcome::fail:
      return "FAIL";
    case CheckOutcome::missing:
      return "missing";
    case CheckOutcome::known_limitation:
      return "known limitation";
  }
  return "";
}

std::vector<CheckResult> check_figure(const FigureSpec& fig, const Study& study,
                                      const FigureData& data) {
  std::vector<CheckResult> out;
  std::size_t x_output = 0, n_out = study.outputs().size();
  for (std::size_t o = 0; o < n_out; ++o) {
    if (study.outputs()[o].name == fig.x) x_output = o;
  }
  for (const FigureReference& ref : fig.references) {
    if (!ref.is_check()) continue;
    std::size_t y_output = 0;
    for (std::size_t o = 0; o < n_out; ++o) {
      if (study.outputs()[o].name == ref.output) y_output = o;
    }
    const double abs = ref.tol_abs.value_or(0.0), rel = ref.tol_rel.value_or(0.0);
    for (const ReferencePoint& rp : ref.points) {
      CheckResult c;
      c.area = fig.area;
      c.figure = fig.name;
      c.reference = ref.label;
      c.output = ref.output;
      c.x = rp.x;
      c.reference_value = rp.y;
      c.source = ref.source;
      c.trust = ref.trust;
      c.why = ref.tol_why;
      c.known_limitation = ref.known_limitation;
      c.tolerance = abs + rel * std::fabs(rp.y);
      c.tolerance_text = ref.tol_rel && ref.tol_abs
                             ? figure_number(abs) + " + " + figure_number(rel) + " |ref|"
                         : ref.tol_rel ? figure_number(rel) + " |ref|"
                                       : figure_number(abs);
      c.point = fig.x + "=" + figure_number(rp.x);
      for (const auto& [k, v] : rp.where.items()) c.point += ", " + k + "=" + value_text(v);
      for (const FigurePoint& p : data.points) {
        if (!figure_conditions_hold(study, fig.where, p.axes)) continue;
        bool same = true;
        for (const auto& [k, v] : rp.where.items()) same = same && same_json_value(p.axes.at(k), v);
        if (!same) continue;
        const double x = fig.x_is_axis ? axis_number(p.axes.at(fig.x)) : p.values[x_output];
        if (std::isnan(x) || std::fabs(x - rp.x) > 1e-9 * std::max(1.0, std::fabs(rp.x))) continue;
        if (p.state == PointState::ok && !std::isnan(p.values[y_output])) {
          c.computed = p.values[y_output];
        }
        break;
      }
      if (!c.computed) {
        c.outcome = CheckOutcome::missing;
      } else {
        c.error = *c.computed - rp.y;
        const bool within = std::fabs(c.error) <= c.tolerance;
        c.outcome = within                          ? CheckOutcome::pass
                    : !ref.known_limitation.empty() ? CheckOutcome::known_limitation
                                                    : CheckOutcome::fail;
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace rotorsweep::sched
