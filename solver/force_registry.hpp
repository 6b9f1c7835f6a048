#pragma once
// The force models a case can name, in the one order every craft evaluates them, and how
// each is made from the case. A case lists the ones it uses under "force_models" (all of
// them when the key is absent, as a list of names in the input, the way xdyn lists its
// models); build_craft_model makes them through this table and nowhere else.
//
//   name            model (file)                                   left-hand side
//   froude_krylov   FroudeKrylovHydrostatic (forces/froude_krylov)  -
//   radiation       CumminsRadiation or RadiationDamping            A∞ of heave, roll, pitch
//                   (forces/cummins_radiation, radiation_damping)   (convolution model)
//   resistance      CalmWaterResistance (forces/resistance)         -
//   waterjet        Waterjet (forces/waterjet)                      -
//   hull            SlenderBodyHull or Manoeuvring                  Clarke's added mass
//                   (forces/slender_body_hull, manoeuvring)         (regression model)
//   crossflow_drag  CrossflowDrag (forces/crossflow_drag)           -
//   skeg_lift       SkegLift (forces/skeg_lift), variants with skegs -
//   roll_damping    RollDamping (forces/roll_damping)               -
//   corrections     Corrections (forces/corrections)                Y_vdot, N_rdot terms
//
// The Froude-Krylov model comes first: it measures the instantaneous wetted surface that
// the friction of the resistance model uses, so a case that lists "resistance" must list
// "froude_krylov" too. A new force model gets one line in this table (force_registry.cpp)
// and its section in force_sections.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/case.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/force_sections.hpp"
#include "solver/forces/force_model.hpp"
#include "solver/rigid_body.hpp"
#include "solver/state.hpp"

namespace broach {

struct BuildOptions;

/// What a model is made from: the case's parsed sections, the craft's geometry, and the
/// mass it will be integrated with.
struct ModelContext {
  const Case& the_case;
  const ForceModelSections& sections;
  const CraftModel& model;
  const CraftGeometry& geometry;
  const BuildOptions& options;
  int threads = 1;
  Matrix6d rest_added_mass_b = Matrix6d::Zero();  ///< the panel method's, at rest (body axes)
  /// Rigid-body mass plus the rest added mass and every left-hand-side term of the models
  /// made before it; set for the models marked `needs_mass`.
  Matrix6d mass_b = Matrix6d::Zero();
};

/// A made model and what it adds to the left-hand side (the acceleration-proportional
/// terms that belong with the added mass), on the degrees of freedom `added_mass_dofs`.
struct MadeModel {
  std::shared_ptr<const ForceModel> model;  ///< null: the model does not apply (no skegs)
  Matrix6d added_mass_b = Matrix6d::Zero();
  std::vector<int> added_mass_dofs = {0, 1, 2, 3, 4, 5};
};

/// A plain function, so that the table is constant-initialized: it is usable by code that
/// runs before main (a static fixture building a craft).
struct ForceModelEntry {
  std::string_view name;
  /// Made after every model without it, with ModelContext::mass_b filled in.
  bool needs_mass = false;
  MadeModel (*make)(const ModelContext&) = nullptr;
};

/// Every model broach has, in evaluation order.
std::span<const ForceModelEntry> force_model_registry();
/// Their names, in the same order (the default "force_models" list).
std::vector<std::string> force_model_names();

/// The craft's models made from the case's "force_models" list: `models` in evaluation
/// order, and the body's added mass (the rest added mass plus every left-hand-side term).
struct MadeModels {
  std::vector<std::shared_ptr<const ForceModel>> models;
  Matrix6d added_mass_b = Matrix6d::Zero();
};
MadeModels make_force_models(const ModelContext& context, const RigidBody& rigid);

}  // namespace broach
