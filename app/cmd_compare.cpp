// broach compare: two sweeps over the same grid (two hull variants) side by side.
#include <iostream>

#include "app/commands.hpp"
#include "postproc/compare.hpp"
#include "solver/core/input_error.hpp"

namespace broach::app {

void draw_figures(const std::filesystem::path& index, const nlohmann::json& idx);  // cmd_maps.cpp

void add_compare_command(CLI::App& app) {
  struct Opts {
    std::string a, b, out;
    bool no_plots = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd =
      app.add_subcommand("compare",
                         "Two sweeps over the same grid (e.g. two hull variants) side by side: the "
                         "boundary shift per\n"
                         "line, the cells whose regime changed, difference maps (B - A) of the "
                         "maximum heading deviation\n"
                         "and of the mean speed. Grids that do not match are refused (exit 2).");
  cmd->add_option("A", o->a, "first sweep results (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("B", o->b, "second sweep results (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_flag("--no-plots", o->no_plots, "write the numbers only (no matplotlib)");
  cmd->callback([o] {
    postproc::SweepOutcomes a, b;
    for (auto [file, s] : {std::pair{&o->a, &a}, std::pair{&o->b, &b}}) {
      try {
        *s = postproc::load_outcomes(*file);
      } catch (const sweep::StoreError& e) {
        throw InputError(*file, e.what());
      }
    }
    const postproc::CompareResult r = postproc::write_compare(a, b, o->out);
    postproc::print_compare(std::cout, a, b, r);
    std::cout << "Numbers: pairs.csv, changed_cells.csv, boundary_shift.csv, figures.json in "
              << o->out << "\n";
    if (!o->no_plots) draw_figures(std::filesystem::path(o->out) / "figures.json", r.index);
  });
}

}  // namespace broach::app
