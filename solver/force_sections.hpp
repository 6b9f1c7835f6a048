#pragma once
// The force-model sections of a case, parsed and checked when the case is read
// (load_case), so that a typo in any of them is refused before a run starts:
//   "autopilot"    AutopilotConfig (solver/control/autopilot.hpp, Table 4)
//   "radiation"    {"model": "convolution"} (default: CumminsRadiationConfig) or
//                  {"model": "constant", "added_mass": ..., damping fractions}
//   "resistance"   ResistanceConfig (solver/forces/resistance.hpp)
//   "waterjet"     WaterjetConfig (solver/forces/waterjet.hpp)
//   "manoeuvring"  {"hull", "crossflow_drag", "skeg_lift", "roll_damping"}
//   "corrections"  CorrectionsConfig (solver/forces/corrections.hpp)
//   "force_models" the list of models to build (force_registry.hpp; default: all)
// A section left out takes its defaults. build_craft_model configures the models from
// these values.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "solver/control/autopilot.hpp"
#include "solver/forces/corrections.hpp"
#include "solver/forces/crossflow_drag.hpp"
#include "solver/forces/cummins_radiation.hpp"
#include "solver/forces/manoeuvring.hpp"
#include "solver/forces/radiation_damping.hpp"
#include "solver/forces/resistance.hpp"
#include "solver/forces/roll_damping.hpp"
#include "solver/forces/skeg_lift.hpp"
#include "solver/forces/waterjet.hpp"
#include "solver/case.hpp"
#include "solver/core/input_error.hpp"

namespace broach {

/// Which free-surface limit the constant added mass takes (radiation.added_mass).
enum class AddedMassLimit { zero_frequency, infinite_frequency, mixed };

struct RadiationSettings {
  bool convolution = true;  ///< "model": "convolution" (default) or "constant"
  AddedMassLimit limit = AddedMassLimit::mixed;
  RadiationDampingConfig damping;
  CumminsRadiationConfig cummins;
};

struct ForceModelSections {
  /// "force_models": the models the craft is built with, by their registry names
  /// (force_registry.hpp); every one of them when the case does not say.
  std::vector<std::string> models;
  AutopilotConfig autopilot;
  RadiationSettings radiation;
  ResistanceConfig resistance;
  WaterjetConfig waterjet;
  ManoeuvringConfig manoeuvring;
  CrossflowDragConfig crossflow;
  SkegLiftConfig skeg_lift;
  RollDampingConfig roll;
  CorrectionsConfig corrections;
};

/// The sections of the case document `root` (missing ones at their defaults); each
/// problem goes to `issues` with its JSON path.
ForceModelSections parse_force_model_sections(const nlohmann::json& root, InputIssues& issues);

/// The case's sections; every default for a case built in memory without them.
const ForceModelSections& force_models_of(const Case& c);

/// A copy of `c` whose sections `edit` changes (a free rudder, a captive rig's
/// memoryless radiation); `c` keeps its own.
Case with_force_models(const Case& c, const std::function<void(ForceModelSections&)>& edit);

/// A copy of `c` with the top-level section `name` ("autopilot", "radiation",
/// "resistance", "waterjet", "manoeuvring" or "corrections") read from `section` in
/// place of the case's, as load_case reads it; InputError naming the JSON path if it does
/// not parse.
Case with_section(const Case& c, const std::string& name, const nlohmann::json& section);

}  // namespace broach
