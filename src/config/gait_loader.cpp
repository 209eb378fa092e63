#include "leggo/config/gait_loader.hpp"

#include <cmath>
#include <sstream>

#include "leggo/config/yaml_section.hpp"
#include "leggo/gait/gait_support.hpp"

namespace leggo::config {
namespace {

gait::GaitSpec readGait(const std::string& name, Section s) {
  gait::GaitSpec g;
  g.name = name;
  // A stance or a swing of under 2 % of the cycle is an impact, not a step.
  g.duty_factor = s.number("duty_factor", {0.02, 0.98}, "", "share of the step cycle in stance");
  {
    Section offsets = s.section("offsets", "phase offset of each leg in the step cycle");
    for (int i = 0; i < model::kNumLegs; ++i) {
      g.offset[static_cast<std::size_t>(i)] = offsets.number(
          model::kLegNames[static_cast<std::size_t>(i)], {0.0, 1.0, false, true}, "cycles",
          "phase offset");
    }
    offsets.finish();
  }
  {
    Section swing = s.section("swing", "how swing splits into liftoff, midswing and touchdown");
    const Range share{0.01, 0.98};  // each part of a swing takes some of it
    g.split.liftoff = swing.number("liftoff", share, "", "share of swing in liftoff");
    g.split.midswing = swing.number("midswing", share, "", "share of swing in midswing");
    g.split.touchdown = swing.number("touchdown", share, "", "share of swing in touchdown");
    const double sum = g.split.liftoff + g.split.midswing + g.split.touchdown;
    if (std::abs(sum - 1.0) > 1e-9) {
      std::ostringstream msg;
      msg << "liftoff + midswing + touchdown must be 1, got " << sum;
      swing.fail("touchdown", msg.str());
    }
    swing.finish();
  }
  s.finish();
  // A walking gait keeps a tripod of feet down at every phase (whether
  // those feet also hold the robot up is checked against the robot).
  if (const int fewest = gait::minimumSupport(g); fewest < 3) {
    std::ostringstream msg;
    msg << "with these offsets and a duty factor of " << g.duty_factor << ", only " << fewest
        << " feet are down at some phase; a walking gait keeps at least 3";
    s.fail("duty_factor", msg.str());
  }
  return g;
}

gait::GaitTable build(Section root) {
  gait::GaitTable table;
  Section gaits = root.section("gaits", "the gait table, one entry per gait name");
  for (const std::string& name : gaits.keys()) {
    table.gaits.push_back(readGait(name, gaits.section(name, "one gait")));
  }
  if (table.gaits.empty()) gaits.fail("gaits", "the table has no gait");
  gaits.finish();
  root.finish();
  return table;
}

}  // namespace

gait::GaitTable loadGaits(const std::string& path) { return build(Section::parseFile(path)); }

gait::GaitTable loadGaitsFromString(const std::string& text, const std::string& name) {
  return build(Section::parseString(text, name));
}

}  // namespace leggo::config
