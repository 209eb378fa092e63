// The contact scorer on hand-made sequences whose answers are counted here:
// a clean detection 3 ticks late, a bounce shorter than the debounce (an
// impact, not scored), a missed touchdown, an early detection, and a
// contact the run's end cuts short.
#include <gtest/gtest.h>

#include "leggo/experiment/contact_score.hpp"

namespace leggo::experiment {
namespace {

constexpr double kDt = 0.001;

// Feed leg 0's truth and estimate (other legs: always in the air, never detected).
ContactScore score(const std::string& truth, const std::string& est) {
  // Truth above 5 N, debounce below 4.5 ms, detections up to 3.5 ms early.
  ContactScorer scorer(5.0, 0.0045, 0.0035);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    RunRow row;
    row.t = static_cast<double>(k) * kDt;
    row.contact[0] = truth[k] != '0';
    row.normal_force[0] = truth[k] == '1' ? 100.0 : truth[k] == 't' ? 2.0 : 0.0;  // 't': touching, unloaded
    row.contact_est[0] = est[k] == '1';
    scorer.add(row);
  }
  return scorer.finish();
}

TEST(ContactScorer, CountsDelaysImpactsAndMisses) {
  // 3 ticks late at touchdown, 2 late at liftoff.
  const ContactScore a = score("0000011111111110000000", "0000000011111111100000");
  EXPECT_EQ(a.touchdowns, 1);
  EXPECT_EQ(a.liftoffs, 1);
  EXPECT_NEAR(a.touchdown_delay_median_ms, 3.0, 1e-9);
  EXPECT_NEAR(a.liftoff_delay_median_ms, 2.0, 1e-9);
  EXPECT_EQ(a.missed_touchdowns, 0);
  // Leg 0 alone: 10 true ticks, 7 caught (3 late), 2 false after liftoff.
  EXPECT_EQ(a.true_positive, 7);
  EXPECT_EQ(a.false_negative, 3);
  EXPECT_EQ(a.false_positive, 2);
  EXPECT_NEAR(a.precision, 7.0 / 9.0, 1e-12);
  EXPECT_NEAR(a.recall, 7.0 / 10.0, 1e-12);

  // A 2-tick tap before the real landing: merged into the flight, one impact.
  const ContactScore b = score("0001100000111111110000", "0000000000001111111000");
  EXPECT_EQ(b.impacts, 1);
  EXPECT_EQ(b.touchdowns, 1);
  EXPECT_NEAR(b.touchdown_delay_median_ms, 2.0, 1e-9);

  // The detector never sees the contact: one missed touchdown (and liftoff).
  const ContactScore c = score("0000011111111110000000", "0000000000000000000000");
  EXPECT_EQ(c.missed_touchdowns, 1);
  EXPECT_EQ(c.missed_liftoffs, 1);
  EXPECT_EQ(c.recall, 0.0);

  // Touching but carrying 2 N ('t') is not standing on it: the true
  // touchdown is where the load comes, and the detector is on time.
  const ContactScore e = score("0000ttt111111110000000", "0000000111111110000000");
  EXPECT_EQ(e.touchdowns, 1);
  EXPECT_NEAR(e.touchdown_delay_median_ms, 0.0, 1e-9);
  EXPECT_EQ(e.false_negative, 0);

  // Detected 2 ticks early (within 3.5 ms): a negative delay, not a miss.
  const ContactScore d = score("0000011111111110000000", "0001111111111110000000");
  EXPECT_EQ(d.missed_touchdowns, 0);
  EXPECT_NEAR(d.touchdown_delay_median_ms, -2.0, 1e-9);

  // A contact the run's end cuts off after 2 ticks (under the 4.5 ms
  // debounce) may be a tap: not a touchdown, so not a missed one. One that
  // lasted 6 ticks (5 ms) before the end is one.
  const ContactScore f = score("0000011111000000000011", "0000000111110000000000");
  EXPECT_EQ(f.touchdowns, 1);
  EXPECT_EQ(f.missed_touchdowns, 0);
  const ContactScore g = score("0000011111000000111111", "0000000111110000000000");
  EXPECT_EQ(g.touchdowns, 2);
  EXPECT_EQ(g.missed_touchdowns, 1);
}

}  // namespace
}  // namespace leggo::experiment
