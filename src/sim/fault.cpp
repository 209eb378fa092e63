#include "leggo/sim/fault.hpp"

namespace leggo::sim {

std::string_view toString(FaultType t) {
  switch (t) {
    case FaultType::Limp: return "limp";
    case FaultType::Locked: return "locked";
    case FaultType::BrokenLinkage: return "broken_linkage";
    case FaultType::Weak: return "weak";
    case FaultType::EncoderFrozen: return "encoder_frozen";
    case FaultType::EncoderNoise: return "encoder_noise";
    case FaultType::TorqueBias: return "torque_bias";
    case FaultType::ImuDropout: return "imu_dropout";
  }
  return "unknown";
}

std::optional<FaultType> faultTypeNamed(std::string_view name) {
  for (FaultType t : kFaultTypes)
    if (toString(t) == name) return t;
  return std::nullopt;
}

}  // namespace leggo::sim
