name: crowd-random-circle-10
version: 1
description: >
  CrowdNav's circle crossing drawn anew from every seed (random.agents): 10 ORCA agents
  (r 0.3 m, 1 m/s) start on a 4 m circle, each start moved by up to 0.5 m per coordinate
  (CrowdNav's jitter: the preferred speed in m/s, read as metres), at least 0.2 m apart
  (CrowdNav's discomfort_dist), and walk to their start's antipode and back, forever; the
  robot (r 0.3 m, 1 m/s) crosses the circle from (0, -5.2) to (0, 5.2). The agents see the
  robot. For learning setups (NavEnv): a new crowd at every reset.
start: {x: 0.0, y: -5.2, heading_deg: 90}
goal: {x: 0.0, y: 5.2, tolerance: 0.3}
arena: {x_min: -6.0, y_min: -6.0, x_max: 6.0, y_max: 6.0, walls: true}
robot: {profile: jackal-disc, radius: 0.3, max_speed: 1.0, max_wheel_speed: 1.0, nominal_speed: 1.0}
sensor: {profile: jackal, beams: 180, fov_deg: 360, max_range: 6.0, min_range: 0.0, offset: [0.0, 0.0]}
disc_detector: {}
limits: {control_dt: 0.1, physics_substeps: 5, max_time: 30.0, stuck_time: 10.0, stuck_progress: 0.05}
physics: {collision_slop: 0.01}
random:
  agents:
    - count: 10
      layout: circle
      size: 4.0
      jitter: 1.0
      gap: 0.2
      round_trip: true
      motion: {behavior: {type: orca, time_horizon: 5.0, static_time_horizon: 5.0}, speed: 1.0, tolerance: 0.2, safety_margin: 0.05}
