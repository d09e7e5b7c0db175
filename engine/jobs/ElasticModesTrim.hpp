#pragma once
/// \file ElasticModesTrim.hpp
/// Trim of an elastic-blade rotor with its modes computed at the trimmed collective (seed
/// 000: "these modes are calculated at a fixed pitch dependent only on advance ratio", the
/// trim's): trim with the modes at the collective guess, recompute the modes at the trimmed
/// collective, re-trim, until the collective moves less than kModesPitchTolerance.

#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "engine/rotor/RotorConfig.hpp"
#include "engine/rotor/RotorModel.hpp"
#include "engine/rotor/RotorTrim.hpp"

namespace rotorsweep::jobs {

/// The fixed point's tolerance on the collective: |theta0(trim) - modes pitch|, rad (0.001
/// deg: below the 4-digit rounding of the controls the seeds report).
inline constexpr double kModesPitchTolerance = 1e-3 * std::numbers::pi / 180.0;
/// Trims at most this many times (the modes move little with the pitch: for seed 000's
/// soft-in-plane rotor at mu 0.3 the first re-trim moves the collective 7e-5 deg after the
/// first trim moved it 2.0 deg from the guess, so 2 trims suffice).
inline constexpr int kModesPitchMaxTrims = 8;

/// The trimmed rotor and where its modes were computed.
struct ElasticModesTrim {
  std::shared_ptr<const rotor::RotorModel> model;  ///< the rotor of the last trim
  rotor::TrimSolution trim;                        ///< the last trim (with model's modes)
  double modes_pitch = 0.0;  ///< root pitch the last model's modes were computed at, rad
  int trims = 1;             ///< trims run (1: the modes stayed at their given pitch)
  double change = 0.0;       ///< |trimmed theta0 - modes_pitch| of the last trim, rad
};

/// Trims the rotor of `config` from `guess`. A rigid blade, an elastic blade whose modes
/// pitch is fixed (ElasticBladeParams::modes_at_trim false) or a trim that does not move the
/// collective: one trim. Otherwise the fixed-point iteration above, each re-trim starting from
/// the previous trimmed inputs; it stops early (returning that trim) when a trim fails to
/// converge. Deterministic: the same job gives the same sequence of trims.
ElasticModesTrim trim_with_elastic_modes(rotor::RotorConfig config,
                                         const rotor::TrimProblem& problem,
                                         const rotor::RotorInputs& guess,
                                         const rotor::TrimOptions& options);

/// trim.elastic_modes of the result: {pitch_deg (the collective the modes were computed at),
/// source ("trim" or "given"), trims, change_deg (|trimmed theta0 - pitch_deg|),
/// modes [{label, frequency_per_rev}] in vacuo at that pitch}.
nlohmann::json elastic_modes_trim_json(const ElasticModesTrim& trimmed);

}  // namespace rotorsweep::jobs
