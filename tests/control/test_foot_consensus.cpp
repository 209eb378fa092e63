// The stance feet's vote on the body velocity (foot_consensus.hpp), on
// readings built by hand: the median and the gate worked out here.
#include <gtest/gtest.h>

#include "leggo/control/foot_consensus.hpp"

namespace leggo::control {
namespace {

FootVotes sixReading(const Eigen::Vector3d& v) {
  FootVotes votes;
  for (FootVote& f : votes) {
    f.candidate = true;
    f.velocity = v;
  }
  return votes;
}

TEST(FootConsensus, RefusesTheOneFootThatReadsAnotherVelocity) {
  FootVotes votes = sixReading({0.5, 0.0, 0.0});
  votes[1].velocity.y() = 0.01;  // noise
  votes[4].velocity = {0.5, 0.3, 0.0};  // slipping sideways
  // noise 0.05 m/s: variance 2 · 0.05² = 0.005; 0.3² / 0.005 = 18 > 16.3, 0.01² / 0.005 = 0.02.
  EXPECT_EQ(voteOnVelocity(votes, 0.05, 16.3), 1);
  for (std::size_t i = 0; i < votes.size(); ++i) EXPECT_EQ(votes[i].agrees, i != 4) << i;
}

TEST(FootConsensus, AMedianOfThreeOutvotesOneOfThem) {
  FootVotes votes = sixReading({0.5, 0.0, 0.0});
  for (std::size_t i : {1u, 3u, 5u}) votes[i].candidate = false;  // a tripod in the air
  votes[2].velocity = {0.0, 0.0, 0.0};  // a stubbed foot: 0.5² / 0.005 = 50
  EXPECT_EQ(voteOnVelocity(votes, 0.05, 16.3), 1);
  EXPECT_FALSE(votes[2].agrees);
  EXPECT_TRUE(votes[0].agrees);
  EXPECT_TRUE(votes[4].agrees);
}

TEST(FootConsensus, TwoFeetCannotTellWhichOfThemSlips) {
  FootVotes votes = sixReading({0.5, 0.0, 0.0});
  for (std::size_t i : {1u, 2u, 3u, 5u}) votes[i].candidate = false;
  votes[4].velocity = {2.0, 0.0, 0.0};
  EXPECT_EQ(voteOnVelocity(votes, 0.05, 16.3), 0);
  EXPECT_TRUE(votes[0].agrees && votes[4].agrees);
}

TEST(FootConsensus, AnUnsureContactWidensItsGate) {
  // 0.25 m/s off: 0.0625 / 0.005 = 12.5 passes at weight 1; 0.3 m/s (18)
  // is refused at weight 1 and passes at weight 0.6 (18 · 0.6 = 10.8).
  FootVotes votes = sixReading({0.5, 0.0, 0.0});
  votes[0].velocity.x() = 0.75;
  votes[3].velocity.x() = 0.8;
  EXPECT_EQ(voteOnVelocity(votes, 0.05, 16.3), 1);
  EXPECT_TRUE(votes[0].agrees);
  EXPECT_FALSE(votes[3].agrees);
  votes[3].weight = 0.6;
  EXPECT_EQ(voteOnVelocity(votes, 0.05, 16.3), 0);
}

}  // namespace
}  // namespace leggo::control
