// rotorad downwash: build the flat-wake downwash tables of a case (seed eq. 161-165) and write
// them to a file (by default where the case reads them from).
#include "cli/commands.h"
#include "io/downwash_tables.h"
#include "io/model_from_case.h"

#include <fmt/core.h>

#include <memory>

namespace rotorad::cli {

namespace {

struct DownwashOptions {
  CaseOptions c;
  std::string out;
};

int run_downwash(const DownwashOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model(c.helicopter);
  if (model.tail_surfaces().empty() && !model.has_tail_rotor())
    throw CaseError(c.source, "tail", "the case has no tail surfaces and no tail rotor: no downwash to tabulate");
  const std::string path = o.out.empty() ? default_downwash_path(c) : o.out;
  const DownwashTableSet set = build_downwash_tables(model);
  try {
    write_downwash_file(path, model, set, o.out.empty() ? ParentDirectories::kCreate : ParentDirectories::kMustExist);
  } catch (const std::exception& e) {
    throw CaseError(path, o.out.empty() ? "tail.wake.table_file" : "--out",
                    std::string("cannot write file: ") + e.what());
  }
  size_t points = 0;
  for (const auto& t : set.surfaces) points += t.values.size();
  points += set.tail_rotor.values.size();
  fmt::print("wrote {} ({} tables, {} points, inputs hash {})\n", path,
             set.surfaces.size() + (set.tail_rotor.empty() ? 0 : 1), points, downwash_inputs_hash(model));
  if (!c.helicopter.tail_wake.enabled)
    fmt::print("note: tail.wake.enabled is false in this case, so the model does not use them\n");
  return 0;
}

}  // namespace

Runner register_downwash(CLI::App& app) {
  auto o = std::make_shared<DownwashOptions>();
  CLI::App* cmd = app.add_subcommand("downwash", "build the main-rotor downwash tables of the tail and write them");
  add_case_options(cmd, o->c);
  cmd->add_option("--out", o->out, "output file, JSON (or CBOR if it ends in .cbor; default: the case's cache, CBOR)");
  return [o] { return run_downwash(*o); };
}

}  // namespace rotorad::cli
