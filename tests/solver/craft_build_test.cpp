// The craft build: the same craft whatever the number of threads it may use.
#include <gtest/gtest.h>

#include "knrm_craft.hpp"
#include "solver/forces/manoeuvring.hpp"

namespace broach {
namespace {

// The rest added mass of the "mixed" limit solves the rigid-wall and the zero-potential
// problems side by side with two threads, one after the other with one: bitwise equal
// matrices (each solve is single-threaded either way), at a coarse 24 panels along.
TEST(CraftBuild, AddedMassIsBitwiseTheSameWithOneOrTwoThreads) {
  BuildOptions one, two;
  one.panels_along = two.panels_along = 24;
  one.threads = 1;
  two.threads = 2;
  const BuiltCraft a = build_craft_model(testing::knrm_case(), "bare", one);
  const BuiltCraft b = build_craft_model(testing::knrm_case(), "bare", two);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_EQ(a.craft.body.added_mass_b(i, j), b.craft.body.added_mass_b(i, j)) << i << "," << j;
  EXPECT_GT(a.craft.body.added_mass_b(1, 1), a.craft.body.mass_kg * 1e-3);
}

std::vector<std::string> model_names(const Craft& craft) {
  std::vector<std::string> out;
  for (const auto& f : craft.forces) out.emplace_back(f->name());
  return out;
}

// The case's "force_models" list is what the craft is built with, in the registry's order
// whatever the list's; a model left out takes its left-hand-side terms with it (the
// Clarke regressions' added mass).
TEST(CraftBuild, TheCaseForceModelListIsWhatTheCraftIsBuiltWith) {
  const Case clarke = with_force_models(testing::knrm_case_constant_radiation(),
                                        [](ForceModelSections& f) {
                                          f.manoeuvring = ManoeuvringConfig{};
                                          f.manoeuvring.apply_added_mass = true;
                                        });
  const BuiltCraft all = build_craft_model(clarke, "skegs", testing::cached(20));
  EXPECT_EQ(model_names(all.craft),
            (std::vector<std::string>{"froude_krylov_hydrostatic", "radiation_damping", "resistance", "waterjet",
                                      "manoeuvring", "crossflow_drag", "skeg_lift", "roll_damping", "corrections"}));
  const Case few = with_force_models(clarke, [](ForceModelSections& f) { f.models = {"waterjet", "froude_krylov"}; });
  const BuiltCraft some = build_craft_model(few, "skegs", testing::cached(20));
  EXPECT_EQ(model_names(some.craft), (std::vector<std::string>{"froude_krylov_hydrostatic", "waterjet"}));
  const auto* hull = dynamic_cast<const Manoeuvring*>(all.craft.find_model("manoeuvring"));
  ASSERT_NE(hull, nullptr);
  const Matrix6d clarke_added = all.craft.body.added_mass_b - some.craft.body.added_mass_b;
  EXPECT_NEAR(clarke_added(1, 1), hull->added_mass_b()(1, 1), 1e-9 * std::abs(hull->added_mass_b()(1, 1)));
  EXPECT_GT(std::abs(clarke_added(1, 1)), 0);
}

// A craft made from another by with_models shares its models, replaces the one named and
// adds the others; the first craft is left as it was.
TEST(CraftBuild, WithModelsMakesANewCraftAndLeavesTheOldOneAlone) {
  const Craft& base = testing::knrm_craft(20).craft;
  const ForceModel* resistance = base.find_model("resistance");
  const ForceModel* jet = base.find_model("waterjet");
  Matrix6d extra = Matrix6d::Zero();
  extra(1, 1) = 123.0;
  const Craft made = with_models(base, base.body.added_mass_b,
                                 {{base.forces.front(), "resistance"}, {base.forces.back(), "", extra}});
  EXPECT_EQ(base.find_model("resistance"), resistance);
  EXPECT_EQ(made.forces.size(), base.forces.size() + 1);
  EXPECT_EQ(made.find_model("waterjet"), jet);  // shared, not copied
  EXPECT_EQ(made.find_model("resistance"), nullptr);
  EXPECT_EQ(made.body.added_mass_b(1, 1), base.body.added_mass_b(1, 1) + 123.0);
  EXPECT_EQ(made.body.added_mass_b(2, 2), base.body.added_mass_b(2, 2));
  EXPECT_THROW(with_models(base, base.body.added_mass_b, {{jet ? base.forces.front() : nullptr, "no_such_model"}}),
               std::logic_error);
  const Craft only = with_only(base, {"waterjet", "froude_krylov_hydrostatic"});
  ASSERT_EQ(only.forces.size(), 2u);
  EXPECT_EQ(only.forces[0]->name(), "froude_krylov_hydrostatic");
}

}  // namespace
}  // namespace broach
