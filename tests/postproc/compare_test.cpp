// broach compare's numbers (postproc/compare.hpp) on two synthetic stores over the same
// grid: B's peak speed is A's plus 0.1 c, so "marginal begins" moves down in Fr by exactly
// 0.1 / (d(peak/c)/dFr), and the one cell between the two boundaries changes label.
#include "postproc/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "synthetic_store.hpp"

namespace broach::postproc {
namespace {

using testing::Behaviour;

// peak / c = 2 Fr + offset (slope 2), mean 0.5 c. A: offset 0.15, 0.9 at Fr 0.375; B: offset
// 0.25, 0.9 at Fr 0.325. On the grid Fr 0.2, 0.35, 0.5 the cell at 0.35 changes: A 0.85 c
// (none), B 0.95 c (marginal); the boundary moves by −0.05 on both λ/L lines.
std::vector<testing::SyntheticRun> map_with_offset(double offset, const std::string& variant) {
  return testing::synthetic_map(
      {0.2, 0.35, 0.5}, {1.0, 2.0}, 0,
      [offset](double Fr, double) {
        Behaviour b;
        b.mean_over_c = 0.5;
        b.peak_over_c = 2 * Fr + offset;
        return b;
      },
      variant);
}

TEST(Compare, DetectsTheChangedCellAndTheBoundaryShift) {
  const auto dir = testing::scratch();
  testing::write_synthetic_store(dir / "a.h5", map_with_offset(0.15, "bare"));
  testing::write_synthetic_store(dir / "b.h5", map_with_offset(0.25, "skegs"));
  const SweepOutcomes a = classify_store(dir / "a.h5"), b = classify_store(dir / "b.h5");
  const CompareResult r = write_compare(a, b, dir / "cmp");
  ASSERT_EQ(r.pairs.size(), 6u);
  std::size_t changed = 0;
  for (const auto& p : r.pairs) {
    if (!p.changed()) continue;
    ++changed;
    EXPECT_DOUBLE_EQ(a.cells[p.a].point.Fr, 0.35);
    EXPECT_EQ(a.cells[p.a].surf, "none");
    EXPECT_EQ(b.cells[p.b].surf, "marginal");
    EXPECT_TRUE(p.surf_changed);
    EXPECT_FALSE(p.broach_changed);
  }
  EXPECT_EQ(changed, 2u);  // Fr 0.35 at λ/L 1.0 and 2.0
  int shifts = 0;
  for (const auto& s : r.shifts) {
    if (s.kind != LabelKind::surf || s.to != "marginal") continue;
    ++shifts;
    EXPECT_EQ(s.line.variant, "bare");
    EXPECT_EQ(s.variant_b, "skegs");
    EXPECT_NEAR(s.Fr_a, 0.375, 1e-12);
    EXPECT_NEAR(s.Fr_b, 0.325, 1e-12);
    EXPECT_NEAR(s.shift(), -0.05, 1e-12);
  }
  EXPECT_EQ(shifts, 2);
  // The lists on disk.
  std::ifstream f(dir / "cmp" / "changed_cells.csv");
  std::string header, line;
  std::getline(f, header);
  int rows = 0;
  while (std::getline(f, line)) {
    ++rows;
    EXPECT_NE(line.find(",none,marginal,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 2);
  std::ifstream bs(dir / "cmp" / "boundary_shift.csv");
  std::stringstream all;
  all << bs.rdbuf();
  EXPECT_NE(all.str().find("surf,none,marginal,0.375,0.325,-0.0"), std::string::npos) << all.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "cmp" / "figures.json"));
}

TEST(Compare, RefusesGridsThatDoNotMatchNamingTheAxis) {
  const auto dir = testing::scratch();
  testing::write_synthetic_store(dir / "a.h5", map_with_offset(0.15, "bare"));
  auto other = testing::synthetic_map({0.2, 0.3, 0.5}, {1.0, 2.0}, 0,
                                      [](double, double) { return Behaviour{}; });
  testing::write_synthetic_store(dir / "b.h5", other);
  const SweepOutcomes a = classify_store(dir / "a.h5"), b = classify_store(dir / "b.h5");
  try {
    check_same_grid(a, b);
    FAIL() << "mismatched grids accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.issues().empty());
    EXPECT_NE(e.issues()[0].message.find("Fr: A has [0.2, 0.35, 0.5], B has [0.2, 0.3, 0.5]"),
              std::string::npos)
        << e.issues()[0].message;
  }
  EXPECT_THROW(write_compare(a, b, dir / "cmp"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "cmp" / "figures.json"));
}

}  // namespace
}  // namespace broach::postproc
