#include "solver/force_registry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/bem_case.hpp"
#include "solver/craft_builder.hpp"
#include "solver/forces/corrections.hpp"
#include "solver/forces/crossflow_drag.hpp"
#include "solver/forces/cummins_radiation.hpp"
#include "solver/forces/froude_krylov.hpp"
#include "solver/forces/manoeuvring.hpp"
#include "solver/forces/radiation_damping.hpp"
#include "solver/forces/resistance.hpp"
#include "solver/forces/roll_damping.hpp"
#include "solver/forces/skeg_lift.hpp"
#include "solver/forces/slender_body_hull.hpp"
#include "solver/forces/waterjet.hpp"
#include "solver/geometry/wetted_surface.hpp"
#include "solver/radiation/frequency_domain.hpp"

namespace broach {
namespace {
constexpr double deg = std::numbers::pi / 180;

// The hydrodynamic database of the mean wetted surface at rest, about G, in the BEM mesh
// frame (the water frame w of the rest pose: x fwd, y port, z up), at the configured
// frequencies and headings, with the ω → 0 and ω → ∞ limits of the Rankine solver. The
// surface is the one `broach bem CASE` uses (rest_wetted_surface: made triangle-symmetric
// for the port–starboard solve), so both share a hull key and a cache. From `source` if
// given (a cache), else computed; deterministic for any thread count.
radiation::HydroDatabase rest_database(const Case& c, const CraftModel& m, const Equilibrium& rest,
                                       const CumminsRadiationConfig& cfg, const HydroDatabaseSource& source,
                                       int threads) {
  const CaseWettedSurface wet = rest_wetted_surface(
      m, rest, "case " + c.name + ", variant " + m.variant + ", panel length " + std::to_string(m.panel_length_m) + " m");
  radiation::BemOptions o;
  o.rho = c.environment.rho_kg_m3;
  o.g = c.environment.g_m_s2;
  o.irregular_frequency_lid = cfg.irregular_frequency_lid;
  const std::vector<double> omegas = radiation::uniform_omegas(cfg.omega_from_rad_s, cfg.omega_to_rad_s, cfg.omega_count);
  std::vector<double> headings;
  for (double h : cfg.heading_deg) headings.push_back(h * deg);
  std::sort(headings.begin(), headings.end());
  // The body (its Rankine assembly, seconds on a ship) is made only when the database is
  // computed: a cached database costs the key's hash.
  const auto compute = [&] {
    const radiation::BemBody body(wet.wetted_w, wet.G_w, o);
    return radiation::build_hydro_database(wet.wetted_w, body, omegas, headings, threads, wet.description);
  };
  if (!source) return compute();
  return source(radiation::hull_key(wet.wetted_w, wet.G_w, o), omegas, headings, compute);
}

MadeModel froude_krylov(const ModelContext& x) {
  FroudeKrylovConfig fk;
  fk.rho_kg_m3 = x.the_case.environment.rho_kg_m3;
  fk.g_m_s2 = x.the_case.environment.g_m_s2;
  return {std::make_shared<FroudeKrylovHydrostatic>(transformed(x.model.mesh_h, X_bh(x.model.G_h)), fk)};
}

// Cummins (convolution): A∞ of heave, roll, pitch on the left-hand side, replacing the
// Rankine limits of that block; the memory, speed terms and diffraction as a force
// (cummins_radiation.hpp). Constant: damping as fractions of critical of the hydrostatic
// stiffness and the mass.
MadeModel radiation(const ModelContext& x) {
  const RadiationSettings& r = x.sections.radiation;
  const CraftGeometry& g = x.geometry;
  if (r.convolution) {
    auto cummins = std::make_shared<CumminsRadiation>(
        rest_database(x.the_case, x.model, g.rest, r.cummins, x.options.hydro_database, x.threads), r.cummins);
    MadeModel out{cummins, Matrix6d::Zero(), {2, 3, 4}};
    const int hrp[3] = {2, 3, 4};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.added_mass_b(hrp[i], hrp[j]) = cummins->added_mass_infinite_b()(i, j) - x.rest_added_mass_b(hrp[i], hrp[j]);
    return out;
  }
  const Environment& env = x.the_case.environment;
  const double rho_g = env.rho_kg_m3 * env.g_m_s2;
  const Eigen::Vector3d stiffness(rho_g * g.rest.hs.waterplane_area_m2, rho_g * g.volume_m3 * g.rest.GM_T_m,
                                  rho_g * g.volume_m3 * g.rest.GM_L_m);
  const Eigen::Vector3d mass_diag(x.mass_b(2, 2), x.mass_b(3, 3), x.mass_b(4, 4));
  return {std::make_shared<RadiationDamping>(r.damping, stiffness, mass_diag)};
}

MadeModel resistance(const ModelContext& x) {
  return {std::make_shared<CalmWaterResistance>(x.geometry, x.the_case.environment, x.sections.resistance,
                                                x.sections.waterjet.nozzle_z_above_base_m)};
}

MadeModel waterjet(const ModelContext& x) {
  return {std::make_shared<Waterjet>(x.geometry, x.the_case.environment, x.sections.waterjet)};
}

// The bare hull's lateral forces: Clarke's regressions (with their added mass on the
// left-hand side) or slender-body theory on the sections of the rest wetted surface (one
// strip per panel length).
MadeModel hull(const ModelContext& x) {
  const ManoeuvringConfig& cfg = x.sections.manoeuvring;
  const CraftGeometry& g = x.geometry;
  const CraftModel& m = x.model;
  const double rho = x.the_case.environment.rho_kg_m3;
  if (cfg.source == HullLateralSource::slender_body) {
    const int strips = std::max(20, static_cast<int>(std::lround(g.Lwl_m / m.panel_length_m)));
    const Mesh wet = wetted_mesh(m.mesh_h, g.rest.pose.X_wh());
    const double zG = g.rest.pose.zG_w_m;
    const auto compute = [&] { return measure_slender_body_sections(wet, zG, rho, strips); };
    const auto& source = x.options.slender_sections;
    return {std::make_shared<SlenderBodyHull>(
        SlenderBodyHullConfig{cfg.wave_terms},
        source ? source(slender_sections_key(wet, zG, rho, strips), compute) : compute())};
  }
  auto clarke = std::make_shared<Manoeuvring>(cfg, g, x.the_case.environment);
  return {clarke, clarke->added_mass_b()};
}

MadeModel crossflow_drag(const ModelContext& x) {
  return {std::make_shared<CrossflowDrag>(x.sections.crossflow, x.geometry, x.the_case.environment)};
}

MadeModel skeg_lift(const ModelContext& x) {
  if (x.geometry.skegs.empty()) return {};
  return {std::make_shared<SkegLift>(x.sections.skeg_lift, x.geometry, x.the_case.environment)};
}

MadeModel roll_damping(const ModelContext& x) {
  return {std::make_shared<RollDamping>(x.sections.roll, x.geometry, x.the_case.environment, x.mass_b(3, 3))};
}

// Acceleration-proportional terms (injected Y_vdot, N_rdot, or the regression's added
// mass when asked for) belong on the left-hand side with the panel added mass.
MadeModel corrections(const ModelContext& x) {
  auto c = std::make_shared<Corrections>(x.sections.corrections, x.geometry, x.the_case.environment);
  return {c, c->added_mass_b()};
}

constexpr ForceModelEntry kRegistry[] = {
    {"froude_krylov", false, froude_krylov},
    {"radiation", true, radiation},
    {"resistance", false, resistance},
    {"waterjet", false, waterjet},
    {"hull", false, hull},
    {"crossflow_drag", false, crossflow_drag},
    {"skeg_lift", false, skeg_lift},
    {"roll_damping", true, roll_damping},
    {"corrections", false, corrections},
};

}  // namespace

std::span<const ForceModelEntry> force_model_registry() { return kRegistry; }

std::vector<std::string> force_model_names() {
  std::vector<std::string> out;
  for (const auto& e : kRegistry) out.emplace_back(e.name);
  return out;
}

MadeModels make_force_models(const ModelContext& context, const RigidBody& rigid) {
  const std::vector<std::string>& wanted = context.sections.models;
  const auto listed = [&](std::string_view n) { return std::find(wanted.begin(), wanted.end(), n) != wanted.end(); };
  const std::size_t n = std::size(kRegistry);
  std::vector<MadeModel> made(n);
  MadeModels out;
  out.added_mass_b = context.rest_added_mass_b;
  const auto add = [&](const MadeModel& m) {
    for (int i : m.added_mass_dofs)
      for (int j : m.added_mass_dofs) out.added_mass_b(i, j) += m.added_mass_b(i, j);
  };
  // The models without `needs_mass` first, each adding its left-hand-side terms in table
  // order; then the others, with the mass those make.
  for (std::size_t k = 0; k < n; ++k)
    if (!kRegistry[k].needs_mass && listed(kRegistry[k].name)) add(made[k] = kRegistry[k].make(context));
  ModelContext with_mass = context;
  with_mass.mass_b = rigid.rigid_mass() + out.added_mass_b;
  for (std::size_t k = 0; k < n; ++k)
    if (kRegistry[k].needs_mass && listed(kRegistry[k].name)) made[k] = kRegistry[k].make(with_mass);
  for (std::size_t k = 0; k < n; ++k)
    if (kRegistry[k].needs_mass && made[k].model) add(made[k]);
  for (auto& m : made)
    if (m.model) out.models.push_back(std::move(m.model));
  return out;
}

}  // namespace broach
