#include "contacts_file.h"

#include <cmath>
#include <string>
#include <vector>

#include "graspsim/common/error.h"
#include "json_input.h"

namespace graspsim::cli {
namespace {

using nlohmann::json;

class ContactsReader {
 public:
  explicit ContactsReader(const std::filesystem::path& file) : file_(file.string()) {}

  [[noreturn]] void Fail(const std::string& element, const std::string& problem) const {
    throw InputError(InputLocation{file_, 0, element}, problem);
  }

  /// `object`[key], which must be there.
  const json& Member(const json& object, const char* key, const std::string& element) const {
    if (!object.contains(key)) Fail(element, std::string("has no \"") + key + "\"");
    return object.at(key);
  }

  double Number(const json& value, const std::string& element) const {
    if (!value.is_number())
      Fail(element, "must be a number, not " + std::string(value.type_name()));
    const double number = value.get<double>();
    if (!std::isfinite(number)) Fail(element, "is not finite");
    return number;
  }

  math::Vector3 Vector(const json& value, const std::string& element) const {
    if (!value.is_array() || value.size() != 3) Fail(element, "must be an array of 3 numbers");
    math::Vector3 v;
    for (int i = 0; i < 3; ++i) v[i] = Number(value[i], element + "[" + std::to_string(i) + "]");
    return v;
  }

  grasp::GraspContact Contact(const json& entry, size_t index) const {
    const std::string element = "contacts[" + std::to_string(index) + "]";
    if (!entry.is_object())
      Fail(element, "must be an object with \"position\", \"normal\" and \"mu\", not " +
                        std::string(entry.type_name()));
    for (const auto& [key, value] : entry.items())
      if (key != "position" && key != "normal" && key != "mu")
        Fail(element, "unknown member \"" + key + "\" (a contact has position, normal, mu)");
    grasp::GraspContact contact;
    contact.p_F = Vector(Member(entry, "position", element), element + ".position");
    const math::Vector3 normal = Vector(Member(entry, "normal", element), element + ".normal");
    if (!(normal.norm() > 1e-12)) Fail(element + ".normal", "is zero, which is no direction");
    contact.nhat_F = normal.normalized();
    contact.mu = Number(Member(entry, "mu", element), element + ".mu");
    if (contact.mu < 0) Fail(element + ".mu", "must be >= 0 (a friction coefficient)");
    return contact;
  }

 private:
  std::string file_;
};

}  // namespace

ContactsFile ReadContactsFile(const std::filesystem::path& file) {
  const json document = ParseJsonFile(file, "a contacts file");
  const ContactsReader reader(file);
  if (!document.is_object())
    reader.Fail("", "must hold a JSON object {\"contacts\": [...], ...}, not " +
                        std::string(document.type_name()));
  for (const auto& [key, value] : document.items())
    if (key != "contacts" && key != "torque_origin" && key != "max_radius" && key != "cone_edges")
      reader.Fail("", "unknown member \"" + key +
                          "\" (expected contacts, torque_origin, max_radius, cone_edges)");
  ContactsFile result;
  const json& contacts = reader.Member(document, "contacts", "");
  if (!contacts.is_array())
    reader.Fail("contacts",
                "must be an array of contacts, not " + std::string(contacts.type_name()));
  for (size_t i = 0; i < contacts.size(); ++i)
    result.grasp.contacts.push_back(reader.Contact(contacts[i], i));
  result.grasp.p_FTorqueOrigin =
      reader.Vector(reader.Member(document, "torque_origin", ""), "torque_origin");
  result.grasp.max_radius = reader.Number(reader.Member(document, "max_radius", ""), "max_radius");
  if (!(result.grasp.max_radius > 0))
    reader.Fail("max_radius",
                "must be positive (the torque scale: farthest point of the object "
                "from the torque origin)");
  if (document.contains("cone_edges")) {
    const json& edges = document.at("cone_edges");
    if (!edges.is_number_integer() || edges.get<long long>() < 1 || edges.get<long long>() > 100)
      reader.Fail("cone_edges", "must be a whole number from 1 to 100");
    result.cone_edges = edges.get<int>();
  }
  return result;
}

}  // namespace graspsim::cli
