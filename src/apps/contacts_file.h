// The input of `graspsim-cli quality` (docs/cli.md): contacts on an object plus its torque
// origin and max radius, in any consistent length unit.
#pragma once

#include <filesystem>
#include <optional>

#include "graspsim/grasp/contact_wrenches.h"

namespace graspsim::cli {

struct ContactsFile {
  grasp::GraspContacts grasp;     ///< normals made unit
  std::optional<int> cone_edges;  ///< "cone_edges", when the file gives it
};

/// Reads {"contacts": [{"position": [x, y, z], "normal": [nx, ny, nz], "mu": µ}, ...],
/// "torque_origin": [x, y, z], "max_radius": r, "cone_edges": m}. Throws InputError naming the
/// file and the member (e.g. "contacts[2].normal") for anything malformed.
ContactsFile ReadContactsFile(const std::filesystem::path& file);

}  // namespace graspsim::cli
