#include "perception_config.hpp"

#include "gpgstack/config/node.hpp"

namespace gpgstack::perception {

PerceptionConfig load_perception_config(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  config::Map m = doc.root().map();
  PerceptionConfig c;
  auto ms = [](const config::Node& n, int lo, int hi) {
    return std::chrono::milliseconds(n.int_in(lo, hi));
  };
  if (auto v = m.optional("source")) c.source = v->choice(kSourceNames);
  if (auto v = m.optional("scenario")) c.scenario = v->text();
  if (auto v = m.optional("human")) c.human = v->text();
  if (auto v = m.optional("clock")) c.clock = v->choice(kCycleClockNames);
  if (auto v = m.optional("limits")) c.limits = v->choice(solver::kLimitModeNames);
  if (auto v = m.optional("steps")) c.steps = v->int_in(0, 1000000);
  if (auto v = m.optional("episodes")) c.episodes = v->int_in(0, 1000000);
  if (auto v = m.optional("duration_s")) c.duration_s = v->number_in(0.0, 30.0 * 24 * 3600);
  if (auto v = m.optional("simulation_nice")) c.simulation_nice = v->int_in(0, 19);
  if (auto v = m.optional("simulation_cpu")) c.simulation_cpu = v->int_in(-1, 1023);
  if (auto v = m.optional("lockstep_timeout_ms")) c.lockstep_timeout = ms(*v, 10, 600000);
  if (auto v = m.optional("repeat_ms")) c.repeat = ms(*v, 5, 10000);
  if (auto v = m.optional("startup_timeout_ms")) c.startup_timeout = ms(*v, 10, 600000);
  if (auto v = m.optional("record_in")) c.record_in = v->text();
  if (auto v = m.optional("rate")) c.rate = v->number_in(0.01, 1000.0);
  if (auto v = m.optional("belief")) c.belief = v->text();
  if (auto v = m.optional("learning")) c.learning = v->boolean();
  m.finish();
  if (c.source == Source::Record && c.record_in.empty())
    doc.root().fail("source: record needs record_in");
  if (c.episodes == 0 && c.duration_s <= 0.0)
    doc.root().fail("episodes: 0 (until duration_s) needs a duration_s");
  return c;
}

}  // namespace gpgstack::perception
