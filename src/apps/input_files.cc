#include "input_files.h"

#include "graspsim/common/error.h"

namespace graspsim::cli {

void CheckInputFile(const std::filesystem::path& file, const std::string& what) {
  const InputLocation where{file.string(), 0, ""};
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found)
    throw InputError(where, "no such file");
  if (error) throw InputError(where, "cannot open: " + error.message());
  if (std::filesystem::is_directory(status)) throw InputError(where, "is a folder, not " + what);
}

}  // namespace graspsim::cli
