// The input of `graspsim-cli quality` (docs/cli.md): contacts on an object plus its torque
// origin and max radius, in any consistent length unit.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "graspsim/grasp/contact_wrenches.h"
#include "graspsim/grasp/task_wrench_space.h"

namespace graspsim::cli {

struct ContactsFile {
  grasp::GraspContacts grasp;     ///< normals made unit; torsion 0 (point contacts)
  std::optional<int> cone_edges;  ///< "cone_edges", when the file gives it
  /// Each contact's "torsion" (soft finger, §5.6; 0 when absent): the caller decides whether
  /// to use them (quality --soft-fingers).
  std::vector<double> torsions;
  /// "task_wrenches": [[6 numbers], ...], the task wrench space as points.
  std::optional<grasp::TaskWrenchPoints> task_wrenches;
  /// "task_ellipsoid": {"centre": [6], "matrix": [[6], ... 6 rows]}.
  std::optional<grasp::TaskWrenchEllipsoid> task_ellipsoid;
};

/// Reads {"contacts": [{"position": [x, y, z], "normal": [nx, ny, nz], "mu": µ, "torsion": t},
/// ...], "torque_origin": [x, y, z], "max_radius": r, "cone_edges": m, "task_wrenches": ...,
/// "task_ellipsoid": ...} (torsion, cone_edges and the task members optional). Throws InputError
/// naming the file and the member (e.g. "contacts[2].normal") for anything malformed.
ContactsFile ReadContactsFile(const std::filesystem::path& file);

}  // namespace graspsim::cli
