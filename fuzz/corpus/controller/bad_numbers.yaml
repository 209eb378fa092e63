control_rate: 800.5
locomotion: {swing_height: .nan}
