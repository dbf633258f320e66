#pragma once
// The designed record as files: excitation.csv (t + one column per signal; `tras identify`'s
// CSV reader and the scenario `csv` signal read it), excitation.mat (Simulink "structure with
// time" for From Workspace blocks, and plain vectors; read back through config/mat_v5 before it
// replaces the target) and scenario.yaml (simulates the experiment; loaded back to check).
#include <string>

#include "excite/signals.hpp"
#include "excite/spec.hpp"

namespace tras::excite {

inline constexpr const char* kCsvFile = "excitation.csv";
inline constexpr const char* kMatFile = "excitation.mat";
inline constexpr const char* kScenarioFile = "scenario.yaml";
/// The MAT variable holding every signal as one structure with time (values N x signals).
inline constexpr const char* kMatStruct = "excitation";

/// Writes `path` (WriteError when it cannot).
void writeCsv(const Record& r, const ExcitationSpec& spec, const std::string& path);
/// Variables: t (N x 1), one N x 1 vector per signal, `excitation` {time, signals{values,
/// dimensions, label}} and `excitation_<signal>` (one structure with time per signal).
void writeMat(const Record& r, const ExcitationSpec& spec, const std::string& path);
/// The scenario that plays the record (open loop: `input:`, closed loop: `reference:`) from the
/// CSV beside it; the spec's scenario section supplies plant, initial state, noise, ... .
/// Loaded back with config::loadScenario (an InputError names the written file).
void writeScenario(const Record& r, const ExcitationSpec& spec, const std::string& path);

}  // namespace tras::excite
