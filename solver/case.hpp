#pragma once
// A case: everything the solver needs about one craft, read once from a JSON file and
// immutable afterwards. Units are in the JSON key names and converted here (degrees to
// radians, tonnes to kilograms); inside, everything is SI.
//
// Sections (cases/knrm-concept2/case.json is the reference example):
//   "name", "description"  strings
//   "environment"  rho_kg_m3, g_m_s2, nu_m2_s
//   "hull"         the parameters of HullParameters (solver/geometry/hull_form.hpp)
//   "mass"         the bare craft: displacement_t, LCG_from_AP_m, KG_m, kxx_m, kyy_m, kzz_m
//   "mesh"         panels_along, panels_girth, panels_deck, panels_tube_arc
//   "appendages"   "skegs" {...}, "tube" {...} (solver/geometry/appendages.hpp)
//   "variants"     {"name": ["appendage", ...], ...}; "default_variant": a name
//   the force-model sections ("autopilot", "radiation", "resistance", "waterjet",
//   "manoeuvring", "corrections": solver/force_sections.hpp), parsed here too
// Any other key is an error, as is every unknown key inside a section.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/geometry/appendages.hpp"
#include "solver/geometry/hull_form.hpp"
#include "solver/geometry/mesh.hpp"
#include "solver/core/input_error.hpp"

namespace broach {

struct ForceModelSections;

struct Environment {
  double rho_kg_m3 = 1025;  ///< water density, (0, inf)
  double g_m_s2 = 9.81;     ///< gravity, (0, inf)
  double nu_m2_s = 1.19e-6; ///< kinematic viscosity, (0, inf)
};

/// Mass properties of the bare craft (the paper's configuration). G in the hull frame.
struct MassProperties {
  double mass_kg = 0;            ///< displacement_t * 1000
  Eigen::Vector3d G_h = Eigen::Vector3d::Zero();  ///< (LCG from AP, 0, KG)
  double kxx_m = 0, kyy_m = 0, kzz_m = 0;         ///< radii of gyration about G
  Eigen::Matrix3d inertia_G_h() const;            ///< diag(m k^2), hull axes
};

struct MeshResolution {
  int panels_along = 60;   ///< over Lpp; one panel length = Lpp / panels_along, [4, 2000]
  int panels_girth = 14;   ///< keel to sheer, one side, [5, 500]
  int panels_deck = 8;     ///< across the deck, [1, 500]
  int panels_tube_arc = 10;///< around the tube's arc, [3, 500]
  /// The same resolution with `n` panels along and the other counts scaled in proportion
  /// (rounded, at least their minimum), so that panels keep their aspect ratio.
  MeshResolution with_panels_along(int n) const;
};

struct Variant {
  std::string name;
  bool skegs = false;
  bool tube = false;
};

struct Case {
  std::filesystem::path source;  ///< the file it was read from (empty if parsed in memory)
  std::string name;
  std::string description;
  Environment environment;
  HullParameters hull;
  MassProperties mass;
  MeshResolution mesh;
  SkegParameters skegs;
  TubeParameters tube;
  std::vector<Variant> variants;  ///< in file order
  std::string default_variant;
  /// The force-model sections as parsed (solver/force_sections.hpp); shared by copies of the
  /// case. To change one (a test rig, a free rudder), copy it and set a new pointer.
  std::shared_ptr<const ForceModelSections> force_models;

  /// The named variant; InputError naming `where` (a CLI option or JSON path) if absent.
  const Variant& variant(const std::string& name, const std::string& where = "--variant") const;
};

/// Why `name` cannot be a variant name, or empty if it can. One rule for every command,
/// because names become parts of file names (hull --export, maps figures): 1 to 64 of
/// the characters A-Z a-z 0-9 _ . + -, the first a letter or digit; "all" is taken
/// (hull --variant all).
std::string variant_name_problem(const std::string& name);

/// Reads and checks a case; InputError with every issue (JSON paths; malformed JSON with
/// its line and column).
Case load_case(const std::filesystem::path& file);
/// Parses an already-read document, recording issues instead of throwing.
Case parse_case(const nlohmann::json& j, InputIssues& issues);

/// The particulars of Table 1 that come from the geometry and the documented lengths.
struct Particulars {
  double Lpp_m = 0;
  double Loa_m = 0;
  double Boa_m = 0;        ///< overall beam, tube included (as the real craft's Boa)
  double hull_beam_m = 0;  ///< maximum beam of the hull shell alone (deck beam)
  double mesh_beam_m = 0;  ///< maximum beam of this variant's mesh
};

/// A variant ready to float: its mesh (hull frame) and its total mass properties.
struct CraftModel {
  std::string variant;
  Mesh mesh_h;
  double mass_kg = 0;
  Eigen::Vector3d G_h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_G_h = Eigen::Matrix3d::Zero();  ///< about G, hull axes
  std::vector<MassItem> appendages;                        ///< what was added to the bare craft
  Particulars particulars;
  double panel_length_m = 0;  ///< Lpp / panels_along
};

/// Lofts the hull at `resolution`, adds the variant's appendages and their masses
/// (parallel-axis theorem). Deterministic: the same input gives the same bits.
CraftModel build_craft(const Case& c, const Variant& v, const MeshResolution& resolution);
inline CraftModel build_craft(const Case& c, const Variant& v) { return build_craft(c, v, c.mesh); }

/// The bare hull's lofted mesh and sections (no appendages).
LoftedHull loft_hull(const HullParameters& p, const MeshResolution& r);

}  // namespace broach
