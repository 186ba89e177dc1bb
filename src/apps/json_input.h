// Reading a JSON input file (a poses or contacts file) with messages that name the file.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace graspsim::cli {

/// The parsed document; throws InputError naming `file` when it cannot be read or is not JSON.
/// `what` says what the file should be ("a poses file") when it is missing or a folder.
nlohmann::json ParseJsonFile(const std::filesystem::path& file, const std::string& what);

}  // namespace graspsim::cli
