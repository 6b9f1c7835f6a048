#include "solver/force_sections.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "solver/force_registry.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double deg = std::numbers::pi / 180;

AutopilotConfig parse_autopilot(const nlohmann::json& j, InputIssues& issues) {
  AutopilotConfig a;
  JsonReader r(j, "/autopilot", issues);
  a.enabled = r.boolean_or("enabled", a.enabled);
  a.b_s = r.number_or("b_deg_per_deg_s", a.b_s, {0, 1e3});
  a.c = r.number_or("c_deg_per_deg", a.c, {0, 1e3});
  a.max_deflection_rad = deg * r.number_or("max_deflection_deg", a.max_deflection_rad / deg,
                                           {.min = 0, .max = 90, .min_exclusive = true});
  a.max_rate_rad_s = deg * r.number_or("max_rate_deg_s", a.max_rate_rad_s / deg,
                                       {.min = 0, .min_exclusive = true});
  r.reject_unknown();
  return a;
}

RadiationSettings parse_radiation(const nlohmann::json& j, InputIssues& issues) {
  RadiationSettings s;
  JsonReader r(j, "/radiation", issues);
  s.convolution = r.choice_or("model", "convolution", {"convolution", "constant"}) == "convolution";
  if (s.convolution) {
    s.cummins = parse_cummins_radiation_config(r);  // also rejects unknown keys
    return s;
  }
  const std::string lim =
      r.choice_or("added_mass", "mixed", {"zero_frequency", "infinite_frequency", "mixed"});
  s.limit = lim == "zero_frequency"       ? AddedMassLimit::zero_frequency
            : lim == "infinite_frequency" ? AddedMassLimit::infinite_frequency
                                          : AddedMassLimit::mixed;
  s.damping = parse_radiation_damping_config(r);  // also rejects unknown keys
  return s;
}

// "force_models": the registry's names the case uses (all of them when absent).
std::vector<std::string> parse_model_list(const nlohmann::json& root, InputIssues& issues) {
  const std::vector<std::string> known = force_model_names();
  if (!root.is_object() || !root.contains("force_models")) return known;
  const nlohmann::json& list = root.at("force_models");
  if (!list.is_array()) {
    issues.add("/force_models", "expected a list of force-model names");
    return known;
  }
  std::string choices;
  for (const auto& n : known) choices += (choices.empty() ? "" : ", ") + n;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "/force_models/" + std::to_string(i);
    if (!list[i].is_string()) {
      issues.add(where, "expected a force-model name");
      continue;
    }
    const std::string name = list[i].get<std::string>();
    if (std::find(known.begin(), known.end(), name) == known.end())
      issues.add(where, "unknown force model \"" + name + "\": expected one of " + choices);
    else if (std::find(out.begin(), out.end(), name) != out.end())
      issues.add(where, "\"" + name + "\" is listed twice");
    else
      out.push_back(name);
  }
  const auto has = [&](const char* n) { return std::find(out.begin(), out.end(), n) != out.end(); };
  if (has("resistance") && !has("froude_krylov"))
    issues.add("/force_models", "resistance needs froude_krylov (it measures the wetted surface the friction acts on)");
  return out;
}

}  // namespace

ForceModelSections parse_force_model_sections(const nlohmann::json& root, InputIssues& issues) {
  const auto section = [&root](const char* name) -> const nlohmann::json& {
    static const nlohmann::json empty = nlohmann::json::object();
    return root.is_object() && root.contains(name) ? root.at(name) : empty;
  };
  ForceModelSections f;
  f.models = parse_model_list(root, issues);
  f.autopilot = parse_autopilot(section("autopilot"), issues);
  f.radiation = parse_radiation(section("radiation"), issues);
  JsonReader resistance_reader(section("resistance"), "/resistance", issues);
  f.resistance = parse_resistance_config(resistance_reader);
  JsonReader waterjet_reader(section("waterjet"), "/waterjet", issues);
  f.waterjet = parse_waterjet_config(waterjet_reader);
  // "manoeuvring": {"hull": ..., "crossflow_drag": ..., "skeg_lift": ..., "roll_damping": ...}
  JsonReader man(section("manoeuvring"), "/manoeuvring", issues);
  static const nlohmann::json empty_object = nlohmann::json::object();
  auto sub = [&](const std::string& key) {  // JsonReader keeps a pointer: no temporaries
    return JsonReader(man.has(key) ? man.raw(key) : empty_object, man.path_of(key), issues);
  };
  JsonReader hull_r = sub("hull"), cross_r = sub("crossflow_drag"), skeg_r = sub("skeg_lift"),
             roll_r = sub("roll_damping");
  f.manoeuvring = parse_manoeuvring_config(hull_r);
  f.crossflow = parse_crossflow_drag_config(cross_r);
  f.skeg_lift = parse_skeg_lift_config(skeg_r);
  f.roll = parse_roll_damping_config(roll_r);
  man.reject_unknown();
  JsonReader corr_r(section("corrections"), "/corrections", issues);
  f.corrections = parse_corrections_config(corr_r);
  return f;
}

const ForceModelSections& force_models_of(const Case& c) {
  static const ForceModelSections defaults = [] {
    InputIssues none;
    return parse_force_model_sections(nlohmann::json::object(), none);
  }();
  return c.force_models ? *c.force_models : defaults;
}

Case with_force_models(const Case& c, const std::function<void(ForceModelSections&)>& edit) {
  ForceModelSections f = force_models_of(c);
  edit(f);
  Case out = c;
  out.force_models = std::make_shared<const ForceModelSections>(std::move(f));
  return out;
}

Case with_section(const Case& c, const std::string& name, const nlohmann::json& section) {
  InputIssues issues;
  const ForceModelSections read = parse_force_model_sections(nlohmann::json{{name, section}}, issues);
  issues.throw_if_any();
  return with_force_models(c, [&](ForceModelSections& f) {
    if (name == "autopilot") {
      f.autopilot = read.autopilot;
    } else if (name == "radiation") {
      f.radiation = read.radiation;
    } else if (name == "resistance") {
      f.resistance = read.resistance;
    } else if (name == "waterjet") {
      f.waterjet = read.waterjet;
    } else if (name == "manoeuvring") {
      f.manoeuvring = read.manoeuvring;
      f.crossflow = read.crossflow;
      f.skeg_lift = read.skeg_lift;
      f.roll = read.roll;
    } else if (name == "corrections") {
      f.corrections = read.corrections;
    } else {
      throw std::logic_error("with_section: \"" + name + "\" is not a force-model section");
    }
  });
}

}  // namespace broach
