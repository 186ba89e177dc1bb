#include "json_input.h"

#include <fstream>
#include <sstream>

#include "graspsim/common/error.h"
#include "input_files.h"

namespace graspsim::cli {
namespace {

using nlohmann::json;

/// nlohmann's messages start with "[json.exception.parse_error.101] ", which says nothing to a
/// user; the rest names the line, column and problem.
std::string WithoutExceptionId(std::string message) {
  if (const auto end = message.find("] "); message.rfind("[json.", 0) == 0 && end != message.npos)
    message.erase(0, end + 2);
  return message;
}

}  // namespace

json ParseJsonFile(const std::filesystem::path& file, const std::string& what) {
  CheckInputFile(file, what);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(InputLocation{file.string(), 0, ""}, "cannot read the file");
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& error) {
    const std::string message = WithoutExceptionId(error.what());
    throw InputError(InputLocation{file.string(), 0, ""},
                     "not valid JSON (byte " + std::to_string(error.byte) + "): " + message);
  } catch (const json::exception& error) {
    // A number too large for a double (1e400) is not a parse_error and has no byte position.
    throw InputError(InputLocation{file.string(), 0, ""},
                     std::string("not valid JSON: ") + WithoutExceptionId(error.what()));
  }
}

}  // namespace graspsim::cli
