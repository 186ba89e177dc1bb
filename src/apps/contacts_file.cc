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
      if (key != "position" && key != "normal" && key != "mu" && key != "torsion")
        Fail(element,
             "unknown member \"" + key + "\" (a contact has position, normal, mu, torsion)");
    grasp::GraspContact contact;
    contact.p_F = Vector(Member(entry, "position", element), element + ".position");
    const math::Vector3 normal = Vector(Member(entry, "normal", element), element + ".normal");
    if (!(normal.norm() > 1e-12)) Fail(element + ".normal", "is zero, which is no direction");
    contact.nhat_F = normal.normalized();
    contact.mu = Number(Member(entry, "mu", element), element + ".mu");
    if (contact.mu < 0) Fail(element + ".mu", "must be >= 0 (a friction coefficient)");
    return contact;
  }

  /// A contact's "torsion", 0 when it has none.
  double Torsion(const json& entry, size_t index, double mu) const {
    if (!entry.contains("torsion")) return 0;
    const std::string element = "contacts[" + std::to_string(index) + "].torsion";
    const double torsion = Number(entry.at("torsion"), element);
    if (torsion < 0) Fail(element, "must be >= 0 (a torsional friction limit, a length)");
    if (torsion > 0 && mu == 0)
      Fail(element, "needs a friction coefficient mu > 0: torsional friction is friction");
    return torsion;
  }

  grasp::Wrench SixNumbers(const json& value, const std::string& element) const {
    if (!value.is_array() || value.size() != 6) Fail(element, "must be an array of 6 numbers");
    grasp::Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = Number(value[i], element + "[" + std::to_string(i) + "]");
    return w;
  }

  grasp::TaskWrenchPoints TaskWrenches(const json& value) const {
    if (!value.is_array() || value.empty())
      Fail("task_wrenches", "must be a non-empty array of wrenches [fx, fy, fz, tx, ty, tz]");
    grasp::TaskWrenchPoints tws;
    for (size_t i = 0; i < value.size(); ++i)
      tws.wrenches.push_back(SixNumbers(value[i], "task_wrenches[" + std::to_string(i) + "]"));
    return tws;
  }

  grasp::TaskWrenchEllipsoid TaskEllipsoid(const json& value) const {
    if (!value.is_object()) Fail("task_ellipsoid", "must be an object {\"centre\", \"matrix\"}");
    for (const auto& [key, member] : value.items())
      if (key != "centre" && key != "matrix")
        Fail("task_ellipsoid", "unknown member \"" + key + "\" (expected centre, matrix)");
    grasp::TaskWrenchEllipsoid tws;
    if (value.contains("centre"))
      tws.centre = SixNumbers(value.at("centre"), "task_ellipsoid.centre");
    const json& matrix = Member(value, "matrix", "task_ellipsoid");
    if (!matrix.is_array() || matrix.size() != 6)
      Fail("task_ellipsoid.matrix", "must be 6 rows of 6 numbers");
    for (int r = 0; r < 6; ++r)
      tws.A.row(r) = SixNumbers(matrix[r], "task_ellipsoid.matrix[" + std::to_string(r) + "]");
    return tws;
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
    if (key != "contacts" && key != "torque_origin" && key != "max_radius" && key != "cone_edges" &&
        key != "task_wrenches" && key != "task_ellipsoid")
      reader.Fail("", "unknown member \"" + key +
                          "\" (expected contacts, torque_origin, max_radius, cone_edges, "
                          "task_wrenches, task_ellipsoid)");
  ContactsFile result;
  const json& contacts = reader.Member(document, "contacts", "");
  if (!contacts.is_array())
    reader.Fail("contacts",
                "must be an array of contacts, not " + std::string(contacts.type_name()));
  for (size_t i = 0; i < contacts.size(); ++i) {
    result.grasp.contacts.push_back(reader.Contact(contacts[i], i));
    result.torsions.push_back(reader.Torsion(contacts[i], i, result.grasp.contacts.back().mu));
  }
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
  if (document.contains("task_wrenches"))
    result.task_wrenches = reader.TaskWrenches(document.at("task_wrenches"));
  if (document.contains("task_ellipsoid"))
    result.task_ellipsoid = reader.TaskEllipsoid(document.at("task_ellipsoid"));
  return result;
}

}  // namespace graspsim::cli
