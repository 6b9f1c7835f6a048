#pragma once
// The KNRM Concept 2 case built for solver tests (one build per test process).
#include <map>
#include <string>

#include "solver/calm_water.hpp"
#include "solver/craft_builder.hpp"
#include "sweep/hydro_database_store.hpp"
#include "sweep/scheduler.hpp"

namespace broach::testing {

inline const Case& knrm_case() {
  static const Case c = load_case(std::string(BROACH_SOURCE_DIR) + "/cases/knrm-concept2/case.json");
  return c;
}

/// Build options at `panels_along` (0: the case's) that take the panel-method results from
/// the shared cache ($BROACH_CACHE_DIR, which CTest sets to the build tree's test-cache):
/// each hydrodynamic database is computed once per test session, not once per test.
inline BuildOptions cached(int panels_along = 0) {
  return sweep::cached_build_options(panels_along, sweep::default_cache_dir());
}

/// The KNRM case with the constant radiation model (the Rankine added mass and damping as
/// fractions of critical), for the checks of that model.
inline Case knrm_case_constant_radiation() {
  return with_section(knrm_case(), "radiation", {{"model", "constant"}});
}

/// Built at `panels_along` (0: the case's 60) and cached per resolution, shared by every
/// test of the process: read only (a test that changes the craft builds its own).
inline const BuiltCraft& knrm_craft(int panels_along = 0) {
  static std::map<int, BuiltCraft> cache;
  auto it = cache.find(panels_along);
  if (it == cache.end())
    it = cache.emplace(panels_along, build_craft_model(knrm_case(), "bare", cached(panels_along))).first;
  return it->second;
}

inline CalmWaterState calm_state(const BuiltCraft& b, double Fr) {
  return calm_water_equilibrium(b.craft, Fr, -b.geometry.zG_above_water_m, b.geometry.rest.pose.trim_rad);
}

}  // namespace broach::testing
