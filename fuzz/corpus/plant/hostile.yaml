name: x
actuator: {model: two_mass, spring_stiffness: 1e400, spring_damping: .nan, reflected_mass: 1, force_loop_frequency: 1e-300, force_loop_damping: 0, drive_rate: 1e9, nut_coulomb_friction: -0, nut_viscous_friction: 0}
latency: {sensing_ticks: 99999999999999999999, actuation_ticks: -1}
imu: {rate: 0}
encoder: {bits: 1.5, velocity_filter: .inf}
joint_friction: {coulomb: 0, viscous: 0}
model_error: {ground_friction: {min: 1, max: 0.5}}
