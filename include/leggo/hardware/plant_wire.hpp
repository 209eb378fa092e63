#pragma once
// Between the plant interface (plant_state.hpp: what the controller reads and
// writes each tick) and the wire (wire_format.hpp: what crosses the process
// boundary). Field by field; the header fields (version, sequence, stamp) are
// the link's business and left alone. No allocation.

#include "leggo/hardware/wire_format.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::hardware {

void toWire(const plant::PlantState& state, StateMessage& out);
/// The IMU fields are taken only when the message flags them valid (else `out.imu` is left as it was).
void fromWire(const StateMessage& message, plant::PlantState& out);
void toWire(const plant::JointCommand& command, CommandMessage& out);
void fromWire(const CommandMessage& message, plant::JointCommand& out);

}  // namespace leggo::hardware
