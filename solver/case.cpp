#include "solver/case.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>

#include "solver/force_sections.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
const Range kPositive{.min = 0, .min_exclusive = true};
const Range kNonNegative{.min = 0};
const Range kFraction{.min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true};

void read_environment(JsonReader r, Environment& e) {
  e.rho_kg_m3 = r.number("rho_kg_m3", kPositive);
  e.g_m_s2 = r.number("g_m_s2", kPositive);
  e.nu_m2_s = r.number("nu_m2_s", kPositive);
  r.reject_unknown();
}

void read_hull(JsonReader r, HullParameters& h) {
  h.Lpp_m = r.number("Lpp_m", kPositive);
  h.Loa_m = r.number("Loa_m", kPositive);
  h.stern_overhang_m = r.number("stern_overhang_m", kNonNegative);
  h.gunwale_band_m = r.number("gunwale_band_m", {.min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true});
  if (auto k = r.object("keel")) {
    h.keel_height_transom_m = k->number("height_at_transom_m", kNonNegative);
    h.keel_deepest_x_rel = k->number("deepest_x_over_Lpp", kFraction);
    h.keel_height_stem_m = k->number("height_at_stem_m", kNonNegative);
    k->reject_unknown();
  }
  if (auto c = r.object("chine")) {
    h.chine_beam_m = c->number("beam_m", kPositive);
    h.chine_transom_ratio = c->number("transom_beam_ratio", {.min = 0, .max = 1, .min_exclusive = true});
    h.chine_max_x_rel = c->number("max_beam_at_x_over_Lpp", kFraction);
    h.chine_entrance_exponent = c->number("entrance_exponent", {.min = 1, .max = 6});
    c->reject_unknown();
  }
  if (auto d = r.object("deadrise")) {
    h.deadrise_aft_rad = d->number("aft_deg", {.min = 0, .max = 60, .min_exclusive = true, .max_exclusive = true}) * kDeg;
    h.deadrise_constant_to_x_rel = d->number("constant_to_x_over_Lpp", kFraction);
    h.deadrise_stem_rad = d->number("at_stem_deg", {.min = 0, .max = 85, .min_exclusive = true}) * kDeg;
    d->reject_unknown();
  }
  if (auto d = r.object("deck")) {
    h.deck_beam_m = d->number("beam_m", kPositive);
    h.deck_transom_ratio = d->number("transom_beam_ratio", {.min = 0, .max = 1, .min_exclusive = true});
    h.deck_max_x_rel = d->number("max_beam_at_x_over_Lpp", kFraction);
    h.deck_entrance_exponent = d->number("entrance_exponent", {.min = 1, .max = 6});
    d->reject_unknown();
  }
  if (auto s = r.object("sheer")) {
    h.sheer_height_transom_m = s->number("height_at_transom_m", kPositive);
    h.sheer_height_stem_m = s->number("height_at_stem_m", kPositive);
    h.sheer_rise_exponent = s->number("rise_exponent", {.min = 1, .max = 6});
    s->reject_unknown();
  }
  r.reject_unknown();
}

void read_mass(JsonReader r, MassProperties& m) {
  m.mass_kg = 1000.0 * r.number("displacement_t", kPositive);
  m.G_h = Eigen::Vector3d(r.number("LCG_from_AP_m"), 0.0, r.number("KG_m", kPositive));
  m.kxx_m = r.number("kxx_m", kPositive);
  m.kyy_m = r.number("kyy_m", kPositive);
  m.kzz_m = r.number("kzz_m", kPositive);
  r.reject_unknown();
}

void read_mesh(JsonReader r, MeshResolution& m) {
  m.panels_along = r.integer_or("panels_along", 60, {.min = 4, .max = 2000});
  m.panels_girth = r.integer_or("panels_girth", 14, {.min = 5, .max = 500});
  m.panels_deck = r.integer_or("panels_deck", 8, {.min = 1, .max = 500});
  m.panels_tube_arc = r.integer_or("panels_tube_arc", 10, {.min = 3, .max = 500});
  r.reject_unknown();
}

void read_skegs(JsonReader r, SkegParameters& s) {
  s.lateral_offset_m = r.number("lateral_offset_m", kPositive);
  s.trailing_edge_x_m = r.number("trailing_edge_from_AP_m", kNonNegative);
  s.root_chord_m = r.number("root_chord_m", kPositive);
  s.tip_chord_m = r.number("tip_chord_m", kPositive);
  s.span_m = r.number("span_m", kPositive);
  s.thickness_m = r.number("thickness_m", kPositive);
  s.mass_each_kg = r.number("mass_each_kg", kNonNegative);
  r.reject_unknown();
}

void read_tube(JsonReader r, TubeParameters& t) {
  t.diameter_m = r.number("diameter_m", kPositive);
  t.aft_end_x_m = r.number("aft_end_from_AP_m", kNonNegative);
  t.fwd_end_x_m = r.number("fwd_end_from_AP_m", kPositive);
  t.mass_per_length_kg_m = r.number("mass_per_length_kg_m", kNonNegative);
  r.reject_unknown();
}

void read_variants(const nlohmann::json& j, const std::string& path, Case& c, InputIssues& issues) {
  if (!j.is_object() || j.empty()) {
    issues.add(path, "expected an object of variants, {\"bare\": [], \"skegs\": [\"skegs\"], ...}");
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = path + "/" + json_pointer_token(it.key());
    if (const std::string why = variant_name_problem(it.key()); !why.empty()) issues.add(p, why);
    Variant v;
    v.name = it.key();
    if (!it.value().is_array()) {
      issues.add(p, "expected a list of appendages (\"skegs\", \"tube\"), got " + it.value().dump());
      continue;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < it.value().size(); ++i) {
      const auto& a = it.value()[i];
      const std::string pi = p + "/" + std::to_string(i);
      if (!a.is_string()) {
        issues.add(pi, "expected an appendage name, got " + a.dump());
        continue;
      }
      const std::string s = a.get<std::string>();
      if (!seen.insert(s).second) issues.add(pi, "appendage \"" + s + "\" listed twice");
      if (s == "skegs") v.skegs = true;
      else if (s == "tube") v.tube = true;
      else issues.add(pi, "unknown appendage \"" + s + "\": expected skegs or tube");
    }
    c.variants.push_back(v);
  }
}

}  // namespace

Eigen::Matrix3d MassProperties::inertia_G_h() const {
  return Eigen::Vector3d(mass_kg * kxx_m * kxx_m, mass_kg * kyy_m * kyy_m, mass_kg * kzz_m * kzz_m)
      .asDiagonal();
}

MeshResolution MeshResolution::with_panels_along(int n) const {
  MeshResolution r = *this;
  const double f = static_cast<double>(n) / panels_along;
  r.panels_along = n;
  r.panels_girth = std::max(5, static_cast<int>(std::lround(panels_girth * f)));
  r.panels_deck = std::max(1, static_cast<int>(std::lround(panels_deck * f)));
  r.panels_tube_arc = std::max(3, static_cast<int>(std::lround(panels_tube_arc * f)));
  return r;
}

std::string variant_name_problem(const std::string& n) {
  const auto allowed = [](unsigned char ch) {
    return std::isalnum(ch) || ch == '_' || ch == '.' || ch == '+' || ch == '-';
  };
  const std::string shown =
      nlohmann::json(n).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (n.empty() || n.size() > 64 || !std::all_of(n.begin(), n.end(), allowed) ||
      !std::isalnum(static_cast<unsigned char>(n.front())))
    return "variant name " + shown +
           " is not allowed: 1 to 64 letters, digits and _ . + -, starting with a letter or digit "
           "(names become parts of file names)";
  if (n == "all") return "variant name \"all\" is taken (broach hull --variant all)";
  return "";
}

const Variant& Case::variant(const std::string& n, const std::string& where) const {
  for (const auto& v : variants)
    if (v.name == n) return v;
  std::string list;
  for (const auto& v : variants) list += (list.empty() ? "" : ", ") + v.name;
  throw InputError(where, "unknown variant \"" + n + "\": this case has " + list);
}


Case parse_case(const nlohmann::json& j, InputIssues& issues) {
  Case c;
  JsonReader r(j, "", issues);
  if (!r.ok()) return c;
  c.name = r.string("name");
  c.description = r.string_or("description", "");
  if (auto e = r.object("environment")) read_environment(*e, c.environment);
  if (auto h = r.object("hull")) read_hull(*h, c.hull);
  if (auto m = r.object("mass")) read_mass(*m, c.mass);
  if (auto m = r.object("mesh", false)) read_mesh(*m, c.mesh);
  bool have_skegs = false, have_tube = false;
  if (auto a = r.object("appendages", false)) {
    if (auto s = a->object("skegs", false)) {
      read_skegs(*s, c.skegs);
      have_skegs = true;
    }
    if (auto t = a->object("tube", false)) {
      read_tube(*t, c.tube);
      have_tube = true;
    }
    a->reject_unknown();
  }
  if (r.has("variants")) {
    read_variants(r.raw("variants"), "/variants", c, issues);
  } else {
    r.raw("variants");
    c.variants.push_back({"bare", false, false});
  }
  c.default_variant = r.string_or("default_variant", c.variants.empty() ? "bare" : c.variants.front().name);
  for (const char* s : {"force_models", "autopilot", "radiation", "resistance", "waterjet", "manoeuvring", "corrections"})
    if (r.has(s)) r.raw(s);  // read below, by parse_force_model_sections
  r.reject_unknown();
  c.force_models = std::make_shared<const ForceModelSections>(parse_force_model_sections(j, issues));

  // Cross checks, only on values that parsed (a NaN already has its issue).
  const std::size_t before = issues.size();
  if (before == 0) {
    validate(c.hull, "/hull", issues);
    if (issues.size() == before) {
      const HullForm form(c.hull);
      if (have_skegs) validate(c.skegs, form, "/appendages/skegs", issues);
      if (have_tube) validate(c.tube, form, "/appendages/tube", issues);
    }
  }
  for (std::size_t i = 0; i < c.variants.size(); ++i) {
    const auto& v = c.variants[i];
    if (v.skegs && !have_skegs)
      issues.add("/variants/" + v.name, "uses skegs but /appendages/skegs is missing");
    if (v.tube && !have_tube)
      issues.add("/variants/" + v.name, "uses tube but /appendages/tube is missing");
  }
  if (std::none_of(c.variants.begin(), c.variants.end(),
                   [&](const Variant& v) { return v.name == c.default_variant; }))
    issues.add("/default_variant", "unknown variant \"" + c.default_variant + "\"");
  return c;
}

Case load_case(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const nlohmann::json j = parse_json_text(text, file.string());
  InputIssues issues;
  Case c = parse_case(j, issues);
  issues.throw_if_any();  // every issue at once, each named by its JSON path
  c.source = file;
  return c;
}

LoftedHull loft_hull(const HullParameters& p, const MeshResolution& r) {
  const HullForm form(p);
  const GirthDivision g = divide_girth(form, r.panels_girth);
  return loft(hull_sections(form, r.panels_along, g), r.panels_deck);
}

CraftModel build_craft(const Case& c, const Variant& v, const MeshResolution& r) {
  const HullForm form(c.hull);
  LoftedHull hull = loft_hull(c.hull, r);
  CraftModel m;
  m.variant = v.name;
  m.panel_length_m = c.hull.Lpp_m / r.panels_along;
  m.particulars.Lpp_m = c.hull.Lpp_m;
  m.particulars.Loa_m = c.hull.Loa_m;
  double hull_y = 0;
  for (const auto& p : hull.mesh.vertices) hull_y = std::max(hull_y, std::abs(p.y()));
  m.particulars.hull_beam_m = 2 * hull_y;
  m.particulars.Boa_m = 2 * std::max(hull_y, tube_max_half_breadth(hull, c.tube));
  if (v.skegs) m.appendages.push_back(add_skegs(hull, form, c.skegs, m.panel_length_m));
  if (v.tube) m.appendages.push_back(add_tube(hull, c.tube, r.panels_tube_arc));
  double mesh_y = 0;
  for (const auto& p : hull.mesh.vertices) mesh_y = std::max(mesh_y, std::abs(p.y()));
  m.particulars.mesh_beam_m = 2 * mesh_y;
  m.mesh_h = std::move(hull.mesh);

  // Totals: G = sum m_i G_i / M; I_G = sum (I_i + m_i (|d|^2 1 - d d^T)), d = G_i - G.
  double M = c.mass.mass_kg;
  Eigen::Vector3d first = M * c.mass.G_h;
  for (const auto& a : m.appendages) {
    M += a.mass_kg;
    first += a.mass_kg * a.centroid_h;
  }
  m.mass_kg = M;
  m.G_h = first / M;
  auto shifted = [&](const Eigen::Matrix3d& I, double mass, const Eigen::Vector3d& at) {
    const Eigen::Vector3d d = at - m.G_h;
    return Eigen::Matrix3d(I + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  m.inertia_G_h = shifted(c.mass.inertia_G_h(), c.mass.mass_kg, c.mass.G_h);
  for (const auto& a : m.appendages) m.inertia_G_h += shifted(a.inertia_centroid_h, a.mass_kg, a.centroid_h);
  return m;
}

}  // namespace broach
