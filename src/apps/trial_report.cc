#include "trial_report.h"

#include <map>
#include <set>

namespace graspsim::cli {

TrialReport MakeTrialReport(const motion::Scene& scene, int hand,
                            const motion::GraspTrialOptions& options,
                            const motion::GraspTrialResult& result) {
  TrialReport report;
  report.result = &result;
  // GraspTrialResult keeps the default status of a stage it never reached; the stage's time is
  // what tells (any stage that ran made distance queries, which take well over a nanosecond).
  if (options.approach_distance > 0 && result.approach_ms > 0) report.approach = result.approach;
  if (result.autograsp_ms > 0) report.autograsp = result.grasp;

  const auto& collision = scene.collision();
  std::map<int, int> count_by_body;  // collision bodies are numbered palm first, then chain order
  std::set<int> chains;
  for (const auto& contact : result.object_contacts) {
    TrialContact entry;
    entry.hand_body = collision.name(contact.other);
    const auto& ref = collision.ref(contact.other);
    if (ref.kind == collision::BodyRef::Kind::kRobotLink && ref.index == hand) {
      entry.chain = ref.chain;
      entry.link = ref.link;
      chains.insert(ref.chain);
    }
    entry.object_body = collision.name(contact.body);
    entry.on_object = &contact;
    report.contacts.push_back(std::move(entry));
    ++count_by_body[contact.other];
  }
  for (const auto& [body, count] : count_by_body)
    report.contacts_per_link.emplace_back(collision.name(body), count);
  report.fingers_touching = static_cast<int>(chains.size());
  return report;
}

}  // namespace graspsim::cli
