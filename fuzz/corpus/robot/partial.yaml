name: tiny
mass: {with_battery: 1, without_battery: 1, payload: 0, payload_max: 0}
