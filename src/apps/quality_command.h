// The `quality` subcommand: force closure, ε and volume of contacts given in a JSON file.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

struct QualityCommandOptions {
  std::string file;
  std::string gws = "L1";         ///< "L1" or "Linf"
  std::optional<int> cone_edges;  ///< none: the file's, else 8
  bool json = false;
  bool soft_fingers = false;  ///< use the contacts' "torsion" (soft fingers, §5.6)
  std::string projection;     ///< "force" or "torque"; empty: none unless `fix`
  std::string fix;            ///< "tx=0,ty=0,tz=0": a 3-D slice fixing these coordinates
  bool volume = true;         ///< false (--no-volume): ε by the support search, no hull
};

/// Declares `quality CONTACTS.json [--gws L1|Linf] [--edges M] [--soft-fingers]
/// [--projection force|torque | --fix c=v,c=v,c=v] [--no-volume] [--json]` on `app`.
CLI::App* AddQualityCommand(CLI::App& app, QualityCommandOptions* options);

/// Evaluates the grasp and writes the report to `out`. Throws InputError for a bad file or an
/// L∞ space too large to build.
void RunQualityCommand(const QualityCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
