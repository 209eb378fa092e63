// The gait table: the shipped gaits are as documented, and each kind of
// invalid entry is rejected naming the line and key.
#include <gtest/gtest.h>

#include <cmath>

#include "config_fixtures.hpp"

namespace leggo::config {
namespace {

TEST(GaitLoader, ShippedTableHasThePapersGaits) {
  const auto& table = test::gaitTable();
  for (const char* name : {"tripod", "amble", "ripple", "wave"}) ASSERT_NE(table.find(name), nullptr) << name;
  const auto* tripod = &test::gaitNamed(table, "tripod");
  EXPECT_DOUBLE_EQ(tripod->duty_factor, 0.5);
  // FL, MR, RL against FR, ML, RR.
  using model::LegId;
  auto off = [&](LegId id) { return tripod->offset[static_cast<std::size_t>(id)]; };
  EXPECT_EQ(off(LegId::FL), off(LegId::MR));
  EXPECT_EQ(off(LegId::FL), off(LegId::RL));
  EXPECT_EQ(off(LegId::FR), off(LegId::ML));
  EXPECT_EQ(off(LegId::FR), off(LegId::RR));
  EXPECT_DOUBLE_EQ(std::abs(off(LegId::FL) - off(LegId::FR)), 0.5);
  EXPECT_NEAR(test::gaitNamed(table, "amble").duty_factor, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(test::gaitNamed(table, "ripple").duty_factor, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(test::gaitNamed(table, "wave").duty_factor, 5.0 / 6.0, 1e-12);
}

std::string gaitText(const std::string& duty, const std::string& offsets, const std::string& swing) {
  return "gaits:\n"
         "  mine:\n"
         "    duty_factor: " + duty + "\n"
         "    offsets: " + offsets + "\n"
         "    swing: " + swing + "\n";
}

const std::string kOffsets = "{FL: 0.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5}";
const std::string kSwing = "{liftoff: 0.25, midswing: 0.5, touchdown: 0.25}";

struct BadCase {
  const char* what;
  std::string text;
  int line;
  const char* key;
};

TEST(GaitLoader, InvalidEntriesAreRejectedWithLineAndKey) {
  const std::vector<BadCase> cases = {
      {"duty zero", gaitText("0", kOffsets, kSwing), 3, "gaits.mine.duty_factor"},
      {"duty one", gaitText("1.0", kOffsets, kSwing), 3, "gaits.mine.duty_factor"},
      {"duty text", gaitText("half", kOffsets, kSwing), 3, "gaits.mine.duty_factor"},
      {"offset one", gaitText("0.5", "{FL: 1.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5}", kSwing), 4,
       "gaits.mine.offsets.FL"},
      {"offset negative", gaitText("0.5", "{FL: 0.0, ML: -0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5}", kSwing),
       4, "gaits.mine.offsets.ML"},
      {"missing leg", gaitText("0.5", "{FL: 0.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0}", kSwing), 4,
       "gaits.mine.offsets.RR"},
      {"repeated leg", gaitText("0.5", "{FL: 0.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5, FL: 0.5}", kSwing),
       4, "gaits.mine.offsets.FL"},
      {"unknown leg", gaitText("0.5", "{FL: 0.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5, XX: 0.1}", kSwing),
       4, "gaits.mine.offsets.XX"},
      {"swing sum", gaitText("0.5", kOffsets, "{liftoff: 0.3, midswing: 0.5, touchdown: 0.25}"), 5,
       "gaits.mine.swing.touchdown"},
      {"empty table", "gaits: {}\n", 1, "gaits.gaits"},
      {"no support", gaitText("0.5", "{FL: 0.0, ML: 0.0, RL: 0.0, FR: 0.0, MR: 0.0, RR: 0.0}", kSwing), 3,
       "gaits.mine.duty_factor"},
      {"duty nearly zero", gaitText("1e-9", kOffsets, kSwing), 3, "gaits.mine.duty_factor"},
      {"tripod with gaps", gaitText("0.4", kOffsets, kSwing), 3, "gaits.mine.duty_factor"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    try {
      loadGaitsFromString(c.text, "gaits_test.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find("gaits_test.yaml:"), std::string::npos) << e.what();
    }
  }
}

TEST(GaitLoader, AUserGaitIsJustAnEntry) {
  const auto table = loadGaitsFromString(gaitText("0.55", kOffsets, kSwing), "mine.yaml");
  ASSERT_NE(table.find("mine"), nullptr);
  EXPECT_DOUBLE_EQ(test::gaitNamed(table, "mine").duty_factor, 0.55);
}

}  // namespace
}  // namespace leggo::config
