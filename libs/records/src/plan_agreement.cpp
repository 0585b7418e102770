#include "gpgstack/records/plan_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace gpgstack::records {

PlanAgreement plan_agreement(const std::vector<messages::Plan>& plans) {
  // (cycle, planner) -> the first solved plan of it.
  std::map<std::pair<std::uint64_t, int>, const messages::Plan*> solved;
  for (const messages::Plan& p : plans)
    if (p.status == messages::PlanStatus::Solved)
      solved.emplace(std::pair{p.cycle, p.vehicle_id}, &p);
  std::map<std::tuple<int, int, int>, PlanAgreement::Entry> entries;
  for (auto a = solved.begin(); a != solved.end(); ++a) {
    for (auto b = std::next(a); b != solved.end() && b->first.first == a->first.first; ++b) {
      const messages::Plan& pa = *a->second;
      const messages::Plan& pb = *b->second;
      for (const messages::PredictedTrajectory& ta : pa.predictions) {
        const auto tb = std::find_if(pb.predictions.begin(), pb.predictions.end(),
                                     [&](const auto& t) { return t.vehicle_id == ta.vehicle_id; });
        if (tb == pb.predictions.end() || tb->states.size() != ta.states.size()) continue;
        PlanAgreement::Entry& e = entries[{pa.vehicle_id, pb.vehicle_id, ta.vehicle_id}];
        e.planner_a = pa.vehicle_id;
        e.planner_b = pb.vehicle_id;
        e.vehicle = ta.vehicle_id;
        ++e.cycles;
        for (std::size_t i = 0; i < ta.states.size(); ++i) {
          const double d = std::abs(ta.states[i] - tb->states[i]);
          if (d > e.max_difference) {
            e.max_difference = d;
            e.worst_cycle = pa.cycle;
          }
        }
      }
    }
  }
  PlanAgreement out;
  for (auto& [key, e] : entries) out.entries.push_back(e);
  return out;
}

}  // namespace gpgstack::records
