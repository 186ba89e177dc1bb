// Plain words for a path that cannot be read, said before any parser tries it.
#pragma once

#include <filesystem>
#include <string>

namespace graspsim::cli {

/// Throws InputError naming `file` when it does not exist, cannot be looked at, or is a folder
/// ("is a folder, not <what>").
void CheckInputFile(const std::filesystem::path& file, const std::string& what);

}  // namespace graspsim::cli
