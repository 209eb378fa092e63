# A mine drive walked the way an autonomy stack would walk it (issue "Going
# the distance"): 100 m of tunnel with two bends, an uneven rocky floor,
# rubble patches and a grade, by path, the controller's estimate corrected
# by the SLAM payload at 2 Hz. The tunnel's walls follow the path; a touch
# of them is counted from MuJoCo (metrics wall_contact_s, wall_touches).
name: mine_tunnel_100m
description: 100 m of mine tunnel by path, two 20° bends, rubble, a 4° grade, SLAM at 2 Hz, 0.4 m/s
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
controller_overrides:
  localization.enabled: true  # the SLAM's poses fused into map -> odom
plant_overrides:
  slam.rate: 2                # Hz; the issue's mission figure
terrain:
  type: tunnel
  friction: 0.8        # assumed: rubber on the mine's rock and dirt; the realistic plant draws ±25 % around it
  length: 101.0        # m: to a metre past the goal
  width: 14.0          # m of ground about y = 0: the tunnel's 5.1 m sideways shift and its walls
  tunnel_width: 3.0    # m between the walls; assumed: a development drive's, as tunnel_amble
  wall_height: 1.5     # m
  rock_height: 0.04    # m, loose rock on the floor, as tunnel_amble
  rock_density: 1.0    # rocks per m², as tunnel_amble
  dirt_height: 0.03    # m, the floor's unevenness, as tunnel_amble
  features:
    - {type: ramp, at: 60.0, length: 20.0, angle: 4.0}   # m, m, deg: the grade, 1.4 m up
    # Rubble: three patches of fallen rock, 6-10 cm tall, on the way.
    - {type: box, at: 15.0, y: 0.3, size: [0.3, 0.4, 0.08]}
    - {type: box, at: 15.6, y: -0.5, size: [0.4, 0.3, 0.06]}
    - {type: box, at: 16.1, y: 0.1, size: [0.25, 0.35, 0.1]}
    - {type: box, at: 42.0, y: 2.6, size: [0.35, 0.3, 0.08]}
    - {type: box, at: 42.5, y: 1.8, size: [0.3, 0.4, 0.06]}
    - {type: box, at: 43.1, y: 3.1, size: [0.3, 0.3, 0.1]}
    - {type: box, at: 88.0, y: 5.4, size: [0.4, 0.35, 0.08]}
    - {type: box, at: 88.7, y: 4.6, size: [0.3, 0.3, 0.06]}
    - {type: box, at: 89.3, y: 5.0, size: [0.35, 0.4, 0.1]}
gait: tripod
step_frequency: 1.0
path:
  speed: 0.4           # m/s; assumed: a careful drive over rubble
  goal_tolerance: 0.2  # m; assumed: a body half-width, as path_bends
  start: 1.0           # s standing first
  points:              # world frame, m; the robot starts at the origin facing +x
    - {x: 0.0, y: 0.0}
    - {x: 35.0, y: 0.0}
    - {x: 49.1, y: 5.13}   # 15 m at 20°
    - {x: 99.1, y: 5.13}
duration: 330.0        # s at most: half as long again as the path at its speed
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
