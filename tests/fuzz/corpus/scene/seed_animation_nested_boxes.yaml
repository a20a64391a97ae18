# Golden scene: assimp-testmodels' Collada anims_with_full_rotations_between_keys.DAE, a chain
# of 64 boxes, each the child of the one before, each turning 360 degrees about the same axis
# over 12 s while its box sits ever farther out along the chain. A child follows its animated
# parent, so box k has turned k times as far: a straight line at t = 0, eight arms at 1.5 s
# (45 degrees a box), four at 3 s. Seen from above, the inner ~20 boxes.
# Frames 0, 36 and 72 (t = 0, 1.5, 3 s at 24 fps) are the goldens.
render: {width: 320, height: 240, samples: 4, fps: 24}
camera:
  fov_y_deg: 50
  position: [0, 40, 0]
  orientation: {look_at: [0, 0, 0], up: [0, 0, -1]}
objects:
  - name: chain
    primitive: cube
    animation: animation
    material: {color: '#e0c080'}
