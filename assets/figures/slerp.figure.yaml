# Figure 3: slerp against naive interpolation. One body turns between the same two
# orientations (Euler angles, intrinsic ZYX) by slerp, by normalised linear interpolation of the
# quaternions (nlerp) and by linear interpolation of the Euler angles; dots mark equal steps of
# t, the curve is the path of the body's x axis on the unit sphere. Change from_deg / to_deg:
# every pose and path is computed by quatcam (math::slerp, math::nlerp, math::from_euler).
figure:
  title: 'Interpolating between two orientations'
  columns: 2
definitions:
  keys: &keys {from_deg: [0, 0, 0], to_deg: [150, 60, 120], order: ZYX, ghosts: 6, body_axis: [1, 0, 0]}
  view: &view
    render: {width: 560, height: 480, samples: 4, background: '#ffffff', shadows: false}
    camera:
      fov_y_deg: 36
      position: [3.4, 2.0, 2.4]
      orientation: {look_at: [0, 0, 0.1], up: [0, 0, 1]}
    lights:
      - {type: directional, direction: [-1, -1.5, -2], intensity: 2.6}
      - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
      - {type: ambient, intensity: 0.5}
views:
  - caption: 'slerp: the shortest arc at constant angular speed (equal steps of t, equal angles).'
    scene:
      <<: *view
      diagrams: [{interpolation: {<<: *keys, methods: [slerp]}}]
  - caption: 'nlerp: the same arc, but faster in the middle than at the ends.'
    scene:
      <<: *view
      diagrams: [{interpolation: {<<: *keys, methods: [nlerp]}}]
  - caption: 'Linear interpolation of the Euler angles: another, longer path.'
    scene:
      <<: *view
      diagrams: [{interpolation: {<<: *keys, methods: [euler]}}]
  - caption: 'The paths of the body x axis: slerp and nlerp share one arc; Euler interpolation leaves it.'
    scene:
      <<: *view
      diagrams: [{interpolation: {<<: *keys, ghosts: 0}}]
