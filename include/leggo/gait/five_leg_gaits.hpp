#pragma once
// Five-leg gaits, one per missing leg, computed from the legs that remain
// (not written in the gait table: they follow from it). The remaining five
// swing one at a time, back to front on the left, then on the right (the
// wave's order, the missing leg skipped), each a fifth of a cycle after the
// last: duty factor 4/5, so four feet are always down. The missing leg's own
// offset is its successor's; its timing is never walked (the controller
// parks it). Named "five_leg_without_<LEG>".

#include <string>

#include "leggo/gait/gait_table.hpp"

namespace leggo::gait {

/// "five_leg_without_RL" for leg 2.
std::string fiveLegGaitName(int missing_leg);

/// The five-leg gait without `missing_leg`, with the split of `like`.
GaitSpec fiveLegGait(int missing_leg, const SwingSplit& like);

/// The table with a five-leg gait for each leg appended (the split of its
/// first gait). Gaits of those names already in it are kept, not added again.
GaitTable withFiveLegGaits(const GaitTable& table);

}  // namespace leggo::gait
