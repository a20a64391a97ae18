# Figure 2: gimbal lock. Three nested rings of roll–pitch–yaw (intrinsic ZYX: yaw about z,
# then pitch about the new y, then roll about the newest x), at a general attitude and at
# pitch 90°, where the outer (yaw) and inner (roll) axes align. Change `angles_deg` or
# `order`: the rings' attitudes are computed by quatcam (math::from_euler, ring by ring).
figure:
  title: 'Gimbal lock: roll–pitch–yaw (intrinsic ZYX)'
  columns: 2
definitions:
  view: &view
    render: {width: 640, height: 470, samples: 4, background: '#ffffff', shadows: false}
    camera:
      fov_y_deg: 36
      position: [4.4, -3.2, 2.0]
      orientation: {look_at: [0, 0, 0.05], up: [0, 0, 1]}
    lights:
      - {type: directional, direction: [-1, -1.5, -2], intensity: 2.6}
      - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
      - {type: ambient, intensity: 0.5}
views:
  - caption: 'General attitude: yaw 30°, pitch 35°, roll 20°. Three independent axes.'
    scene:
      <<: *view
      diagrams:
        - gimbal: {order: ZYX, angles_deg: [30, 35, 20], names: [yaw, pitch, roll]}
  - caption: 'Pitch 90°: the outer (yaw) and inner (roll) axes align; yaw and roll now turn the body about the same axis, one degree of freedom is lost.'
    scene:
      <<: *view
      diagrams:
        - gimbal: {order: ZYX, angles_deg: [30, 90, 20], names: [yaw, pitch, roll]}
