#include "engine/jobs/ElasticBladeJob.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "engine/analysis/Harmonics.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/rotor/ElasticSpanLoads.hpp"
#include "engine/structure/BeamModes.hpp"
#include "engine/structure/TargetFrequencies.hpp"

namespace rotorsweep::jobs {

namespace {

using nlohmann::json;
using structure::BeamSection;

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kBlade = "/rotor/blade";

/// One object of rotor.blade (stiffness or inertia): each field a number or, with "r", an
/// array of one value per radius; linear between radii, constant beyond. Radii are given in
/// units of `length` (1: over R; SI: R in m, the radii in m).
class Distribution {
 public:
  Distribution(const json& blade, const std::string& key, const std::vector<std::string>& fields,
               const std::vector<double>& lower, const std::vector<bool>& open, double length = 1.0)
      : ptr_(kBlade + "/" + key) {
    const auto it = blade.find(key);
    if (it == blade.end()) return;
    const json& o = *it;
    if (!o.is_object()) throw SpecError(ptr_, "expected an object");
    if (const auto r = o.find("r"); r != o.end()) {
      if (!r->is_array() || r->empty())
        throw SpecError(ptr_ + "/r", "expected a non-empty array of radii (over R)");
      for (size_t i = 0; i < r->size(); ++i) {
        const std::string p = ptr_ + "/r/" + std::to_string(i);
        if (!(*r)[i].is_number()) throw SpecError(p, "expected a number");
        const double x = (*r)[i].get<double>() / length;
        if (!(x >= 0.0 && x <= 1.0))
          throw SpecError(p, length == 1.0 ? "expected a radius in [0, 1]"
                                           : "expected a radius in [0, rotor.radius_m] (m)");
        if (i > 0 && !(x > r_.back())) throw SpecError(p, "radii must be increasing");
        r_.push_back(x);
      }
    }
    for (auto f = o.begin(); f != o.end(); ++f) {
      if (f.key() == "r") continue;
      const auto k = std::find(fields.begin(), fields.end(), f.key());
      if (k == fields.end()) throw SpecError(ptr_ + "/" + f.key(), "unknown field");
      const size_t idx = size_t(k - fields.begin());
      const std::string p = ptr_ + "/" + f.key();
      std::vector<double> v;
      if (f->is_number()) {
        v.push_back(f->get<double>());
      } else if (f->is_array()) {
        if (r_.empty()) throw SpecError(p, "an array needs the radii r beside it");
        if (f->size() != r_.size())
          throw SpecError(p, "expected " + std::to_string(r_.size()) + " values (one per r), got " +
                                 std::to_string(f->size()));
        for (const auto& x : *f) {
          if (!x.is_number()) throw SpecError(p, "expected numbers");
          v.push_back(x.get<double>());
        }
      } else {
        throw SpecError(p, "expected a number or an array of numbers");
      }
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string pi = f->is_array() ? p + "/" + std::to_string(i) : p;
        if (!std::isfinite(v[i]) || (open[idx] ? v[i] <= lower[idx] : v[i] < lower[idx]))
          throw SpecError(pi, std::string("expected a number ") + (open[idx] ? "> " : ">= ") +
                                  std::to_string(lower[idx]) + ", got " + std::to_string(v[i]));
      }
      values_.emplace_back(f.key(), std::move(v));
    }
  }
  const std::vector<double>& radii() const { return r_; }
  /// The values given for `field` (empty when absent).
  std::vector<double> values(const std::string& field) const {
    for (const auto& [k, v] : values_)
      if (k == field) return v;
    return {};
  }
  /// Multiplies the values of `field` by `factor` (SI to nondimensional).
  void scale(const std::string& field, double factor) {
    for (auto& [k, v] : values_)
      if (k == field)
        for (double& x : v) x *= factor;
  }
  /// The field at radius x, or `fallback` when the job does not give it.
  double at(const std::string& field, double x, double fallback) const {
    for (const auto& [k, v] : values_) {
      if (k != field) continue;
      if (v.size() == 1 || x <= r_.front()) return v.front();
      if (x >= r_.back()) return v.back();
      const size_t i = size_t(std::upper_bound(r_.begin(), r_.end(), x) - r_.begin()) - 1;
      return v[i] + (x - r_[i]) / (r_[i + 1] - r_[i]) * (v[i + 1] - v[i]);
    }
    return fallback;
  }

 private:
  std::string ptr_;
  std::vector<double> r_;
  std::vector<std::pair<std::string, std::vector<double>>> values_;
};

double number_or(const json& o, const std::string& key, const std::string& ptr, double fallback,
                 double lo, double hi) {
  const auto it = o.find(key);
  if (it == o.end()) return fallback;
  if (!it->is_number()) throw SpecError(ptr, "expected a number");
  const double x = it->get<double>();
  if (!(x >= lo && x <= hi))
    throw SpecError(ptr, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got " + std::to_string(x));
  return x;
}

/// The dimensional references of an SI blade (blade.units "SI").
struct SiReference {
  double radius = 1.0;  ///< R, m
  double omega = 1.0;   ///< Omega, rad/s
};

/// R from rotor.radius_m and Omega from rotor.rpm or rotor.tip_speed_mps / R (both given:
/// they must agree within 1 %).
SiReference si_reference(const json& rotor) {
  const std::string u = kBlade + "/units";
  auto positive = [&](const char* key) {
    const auto it = rotor.find(key);
    if (it == rotor.end()) return 0.0;
    if (!it->is_number() || !(it->get<double>() > 0.0) || !std::isfinite(it->get<double>()))
      throw SpecError(std::string("/rotor/") + key, "expected a number > 0");
    return it->get<double>();
  };
  SiReference ref;
  ref.radius = positive("radius_m");
  if (ref.radius == 0.0) throw SpecError(u, "SI units need rotor.radius_m");
  const double rpm = positive("rpm"), tip = positive("tip_speed_mps");
  if (rpm == 0.0 && tip == 0.0)
    throw SpecError(u, "SI units need the rotor speed: rotor.rpm or rotor.tip_speed_mps");
  ref.omega = rpm > 0.0 ? rpm * 2.0 * std::numbers::pi / 60.0 : tip / ref.radius;
  if (rpm > 0.0 && tip > 0.0 && std::abs(tip / ref.radius / ref.omega - 1.0) > 0.01)
    throw SpecError("/rotor/tip_speed_mps",
                    "disagrees with rotor.rpm and rotor.radius_m by more "
                    "than 1 %");
  return ref;
}

/// SI stiffness and inertia to nondimensional (BeamSection.hpp): stiffnesses over m0 Omega^2
/// R^4 (EA over m0 Omega^2 R^2), mass over m0, lengths over R; m0 the mass per length at the
/// first radius of inertia.mass (a uniform blade: its mass).
void nondimensionalize(Distribution& stiff, Distribution& inert, const SiReference& ref) {
  const auto mass = inert.values("mass");
  if (mass.empty())
    throw SpecError(kBlade + "/inertia/mass", "SI units need the mass per length (kg/m)");
  const double m0 = mass.front(), R = ref.radius, W2 = ref.omega * ref.omega;
  for (const char* f : {"EI_flap", "EI_lag", "GJ"}) stiff.scale(f, 1.0 / (m0 * W2 * R * R * R * R));
  stiff.scale("EA", 1.0 / (m0 * W2 * R * R));
  inert.scale("mass", 1.0 / m0);
  for (const char* f : {"km1", "km2", "kA", "cg_offset", "tension_offset"}) inert.scale(f, 1.0 / R);
}

/// The elastic blade's fields of a job, each checked on its own (no beam built, no sizing).
struct ElasticFields {
  structure::ElasticBladeParams params;
  structure::TargetFrequencies targets;
};

ElasticFields read_fields(const json& job) {
  ElasticFields fields;
  const json& rotor = job.at("rotor");
  const json& blade = rotor.at("blade");
  structure::ElasticBladeParams& out = fields.params;
  auto& beam = out.beam;
  const double inf = std::numeric_limits<double>::infinity();

  bool si = false;
  if (const auto it = blade.find("units"); it != blade.end()) {
    if (*it == "SI") {
      si = true;
    } else if (*it != "nondimensional") {
      throw SpecError(kBlade + "/units", "expected one of nondimensional, SI");
    }
  }
  const SiReference ref = si ? si_reference(rotor) : SiReference{};
  Distribution stiff(blade, "stiffness", {"EI_flap", "EI_lag", "GJ", "EA"}, {0, 0, 0, 0},
                     {true, true, true, true}, ref.radius);
  Distribution inert(blade, "inertia", {"mass", "km1", "km2", "kA", "cg_offset", "tension_offset"},
                     {0, 0, 0, 0, -inf, -inf}, {true, false, true, false, false, false},
                     ref.radius);
  if (si) nondimensionalize(stiff, inert, ref);
  std::vector<double> r = stiff.radii();
  r.insert(r.end(), inert.radii().begin(), inert.radii().end());
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  if (r.empty()) r.push_back(0.0);
  const BeamSection d;  // seed 002's Table 1 (BeamSection.hpp)
  beam.properties.r = r;
  beam.properties.sections.clear();
  for (double x : r) {
    BeamSection s;
    s.EI_flap = stiff.at("EI_flap", x, d.EI_flap);
    s.EI_lag = stiff.at("EI_lag", x, d.EI_lag);
    s.GJ = stiff.at("GJ", x, d.GJ);
    s.EA = stiff.at("EA", x, d.EA);
    s.mass = inert.at("mass", x, d.mass);
    s.km1 = inert.at("km1", x, d.km1);
    s.km2 = inert.at("km2", x, d.km2);
    s.kA = inert.at("kA", x, d.kA);
    s.cg_offset = inert.at("cg_offset", x, d.cg_offset);
    s.tension_offset = inert.at("tension_offset", x, d.tension_offset);
    if (std::abs(s.cg_offset) > s.km2)
      throw SpecError(kBlade + "/inertia/cg_offset",
                      "must not exceed km2 (the radius of gyration about the elastic axis "
                      "includes the cg offset)");
    beam.properties.sections.push_back(s);
  }

  beam.root = number_or(blade, "hinge_offset", kBlade + "/hinge_offset", 0.0, 0.0, 0.5);
  if (const auto it = blade.find("root"); it != blade.end()) {
    if (*it == "hinged") {
      beam.root_type = structure::BeamRoot::hinged;
    } else if (*it != "cantilever") {
      throw SpecError(kBlade + "/root", "expected one of cantilever, hinged");
    }
  }
  beam.control_stiffness =
      number_or(blade, "control_stiffness", kBlade + "/control_stiffness", inf, 0.0, 1e12);
  beam.precone = kDeg * number_or(rotor, "precone_deg", "/rotor/precone_deg", 0.0, -10, 15);
  beam.twist = kDeg * number_or(rotor, "twist_deg", "/rotor/twist_deg", 0.0, -30, 30);
  beam.pitch = 0.0;
  if (const auto t = job.find("trim"); t != job.end() && t->contains("controls_deg"))
    beam.pitch = kDeg * number_or(t->at("controls_deg"), "theta0", "/trim/controls_deg/theta0", 0.0,
                                  -90, 90);
  if (const auto it = blade.find("modes_pitch"); it != blade.end()) {
    const std::string p = kBlade + "/modes_pitch";
    if (it->is_number()) {
      beam.pitch = kDeg * number_or(blade, "modes_pitch", p, 0.0, -90, 90);
      out.modes_at_trim = false;
    } else if (*it != "trim") {
      throw SpecError(p, "expected \"trim\" or a collective pitch in degrees");
    }
  }
  beam.elements = 10;
  if (const auto it = blade.find("elements"); it != blade.end()) {
    if (!it->is_number_integer() || it->get<int>() < 1 || it->get<int>() > 50)
      throw SpecError(kBlade + "/elements", "expected an integer in [1, 50]");
    beam.elements = it->get<int>();
  }
  if (const auto it = blade.find("modes"); it != blade.end() && it->is_object()) {
    out.modes = 0;
    for (auto f = it->begin(); f != it->end(); ++f) {
      const std::string p = kBlade + "/modes/" + f.key();
      int field = -1;
      for (int k = 0; k < 4; ++k)
        if (f.key() == structure::field_name(structure::BeamField(k))) field = k;
      if (field < 0) throw SpecError(p, "unknown family (flap, lag, torsion, axial)");
      if (!f->is_number_integer() || f->get<int>() < 0 || f->get<int>() > 20)
        throw SpecError(p, "expected an integer in [0, 20]");
      out.family_modes[field] = f->get<int>();
      out.modes += f->get<int>();
    }
    if (out.modes < 1 || out.modes > 20)
      throw SpecError(kBlade + "/modes",
                      "expected 1 to 20 modes in all, got " + std::to_string(out.modes));
  } else if (it != blade.end()) {
    if (!it->is_number_integer() || it->get<int>() < 1 || it->get<int>() > 20)
      throw SpecError(kBlade + "/modes",
                      "expected an integer in [1, 20] or an object of counts per family");
    out.modes = it->get<int>();
  }
  if (const auto it = blade.find("damping"); it != blade.end() && it->contains("modes"))
    out.damping = number_or(*it, "modes", kBlade + "/damping/modes", 0.0, 0.0, 1.0);

  structure::TargetFrequencies& targets = fields.targets;
  if (const auto it = blade.find("target_frequencies_per_rev"); it != blade.end()) {
    const std::string p = kBlade + "/target_frequencies_per_rev";
    if (!it->is_object()) throw SpecError(p, "expected an object with flap, lag, torsion");
    for (auto f = it->begin(); f != it->end(); ++f)
      if (f.key() != "flap" && f.key() != "lag" && f.key() != "torsion")
        throw SpecError(p + "/" + f.key(), "unknown field (flap, lag, torsion)");
    targets.flap = number_or(*it, "flap", p + "/flap", 0.0, 1e-9, 50.0);
    targets.lag = number_or(*it, "lag", p + "/lag", 0.0, 1e-9, 50.0);
    targets.torsion = number_or(*it, "torsion", p + "/torsion", 0.0, 1e-9, 50.0);
  }
  return fields;
}

}  // namespace

void check_elastic_blade_fields(const json& job) {
  // A blade without any elastic-only field: read_fields would read the built-in section (seed
  // 002's Table 1) and the hinge offset, precone, twist and collective, which the rigid parse
  // bounds as tightly or more, so it cannot fail (a tenth of a cached plan's semantic parse).
  const json& blade = job.at("rotor").at("blade");
  bool elastic_fields = false;
  for (const char* name : {"units", "stiffness", "inertia", "root", "control_stiffness",
                           "modes_pitch", "elements", "modes", "target_frequencies_per_rev"}) {
    elastic_fields = elastic_fields || blade.contains(name);
  }
  if (const auto d = blade.find("damping"); d != blade.end() && d->is_object())
    elastic_fields = elastic_fields || d->contains("modes");
  if (elastic_fields) (void)read_fields(job);
}

structure::ElasticBladeParams parse_elastic_blade(const json& job) {
  ElasticFields f = read_fields(job);
  // Check the beam as defined (errors name the stiffness and inertia fields) before sizing.
  { const structure::BeamFiniteElements check(f.params.beam); }
  structure::meet_target_frequencies(f.params.beam, f.targets);
  // Per-family counts the beam cannot give are spec errors naming the family.
  if (f.params.per_family())
    (void)structure::beam_modes(structure::BeamFiniteElements(f.params.beam),
                                f.params.family_modes);
  return f.params;
}

json elastic_modes_json(const structure::ElasticBladeParams& blade) {
  const structure::BeamFiniteElements fe(blade.beam);
  const auto modes = blade.per_family() ? structure::beam_modes(fe, blade.family_modes)
                                        : structure::beam_modes(fe, blade.modes);
  constexpr int kStations = 21;
  const double root = blade.beam.root;
  json out = json::array();
  for (const auto& m : modes) {
    std::vector<double> r(kStations), comp[4];
    double largest = 0.0, sign = 1.0;
    for (int i = 0; i < kStations; ++i) {
      r[i] = root + (1.0 - root) * i / (kStations - 1);
      const auto d = fe.deflection(m.shape, r[i]);
      // axial, lag (positive against the rotation, as the rigid blade's), flap, torsion
      const double c[4] = {d(0), -d(1), d(2), d(5)};
      for (int k = 0; k < 4; ++k) {
        comp[k].push_back(c[k]);
        if (std::abs(c[k]) > largest) {
          largest = std::abs(c[k]);
          sign = c[k] < 0.0 ? -1.0 : 1.0;
        }
      }
    }
    const double scale = largest > 0.0 ? sign / largest : 1.0;
    json shape = {{"r", r}};
    json part = json::object();
    for (int k = 0; k < 4; ++k) {
      const char* name = structure::field_name(structure::BeamField(k));
      for (double& v : comp[k]) v *= scale;
      shape[name] = comp[k];
      part[name] = m.share[k];
    }
    out.push_back({{"label", m.label},
                   {"frequency_per_rev", m.frequency},
                   {"participation", part},
                   {"shape", shape}});
  }
  return out;
}

json elastic_blade_loads_json(const rotor::RotorModel& model, const rotor::TrimSolution& trim,
                              int harmonics) {
  const auto& beam = std::get<structure::ElasticBlade>(model.blade()).params().beam;
  std::vector<double> r;
  for (int e = 0; e <= beam.elements; ++e)
    r.push_back(beam.root + (1.0 - beam.root) * e / beam.elements);
  const rotor::ElasticSpanLoads loads(model, r);
  auto ws = model.workspace();
  const auto& S = trim.samples;
  const size_t K = S.psi.size(), R = r.size();
  // [method][component][radius][sample]
  std::vector<std::vector<double>> series[2][3];
  for (auto& m : series)
    for (auto& c : m) c.assign(R, std::vector<double>(K));
  std::vector<double> tip[3];
  for (auto& t : tip) t.resize(K);
  for (size_t k = 0; k < K; ++k) {
    const rotor::ElasticSpanSample at = loads.at(S.psi[k], S.x[k], trim.inputs, ws);
    const rotor::SpanMoments* m[2] = {&at.modal, &at.summation};
    for (int a = 0; a < 2; ++a)
      for (size_t i = 0; i < R; ++i) {
        series[a][0][i][k] = m[a]->flap[i];
        series[a][1][i][k] = m[a]->lag[i];
        series[a][2][i][k] = m[a]->torsion[i];
      }
    for (int c = 0; c < 3; ++c) tip[c][k] = at.tip(c);
  }
  auto harm = [&](const std::vector<double>& y, double scale = 1.0) {
    std::vector<double> v(y);
    for (double& x : v) x *= scale;
    const int nmax = std::min<int>(harmonics, int(v.size()) / 2);
    const Harmonics h = rotorsweep::harmonics(v, nmax);
    return json{{"mean", h.steady}, {"cos", h.cosine}, {"sin", h.sine}};
  };
  json out = {{"r", r},
              {"units",
               "moments over I_beta Omega^2, section principal axes (flap about the chord, lag "
               "about the normal, torsion about the span axis)"}};
  const char* names[3] = {"flap_moment", "lag_moment", "torsion_moment"};
  for (int c = 0; c < 3; ++c) {
    json modal = json::array(), sum = json::array();
    for (size_t i = 0; i < R; ++i) {
      modal.push_back(harm(series[0][c][i]));
      sum.push_back(harm(series[1][c][i]));
    }
    out[names[c]] = {{"modal_curvature", modal}, {"force_summation", sum}};
  }
  out["tip_deflection"] = {{"lag", harm(tip[0])},
                           {"flap", harm(tip[1])},
                           {"torsion_deg", harm(tip[2], 180.0 / std::numbers::pi)}};
  return out;
}

}  // namespace rotorsweep::jobs
