# Golden scene (docs/lighting.md "Shadows"): a cube and a sphere on a floor under a low sun
# (directional) and a spot from the right, both casting: two soft-edged (PCF) shadows of each.
# shadows_off.yaml is the same scene with render.shadows false.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 45
  position: [0, 3.0, 4.2]
  orientation: {look_at: [0, 0.2, 0]}
lights:
  - {type: directional, direction: [-0.7, -1.0, -0.4], intensity: 2.2}
  - {type: spot, position: [2.2, 2.4, 0.8], target: [0, 0, 0], inner_cone_deg: 25, outer_cone_deg: 40, intensity: 14}
  - {type: ambient, intensity: 0.15}
objects:
  - {name: floor, primitive: plane, scale: 5, material: {color: '#c8c8c8', roughness: 0.9}}
  - {name: cube, primitive: cube, position: [-0.6, 0.4, 0], scale: 0.8, material: {color: '#3b82f6', roughness: 0.5}}
  - {name: sphere, primitive: sphere, position: [0.7, 0.45, 0.3], scale: 0.9, material: {color: '#ef4444', roughness: 0.4}}
