# Golden scene: a spot light 2 m above a grey floor, straight down, inner cone 20 degrees and
# outer 30 (half-angles): a disc of full light of radius 2 tan 20 = 0.73 m, a soft rim out to
# 2 tan 30 = 1.15 m, dark beyond; beside it a point light whose range (1 m) ends its light.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 50
  position: [0, 3.2, 3.2]
  orientation: {look_at: [0, 0, 0]}
lights:
  - {type: spot, position: [-0.6, 2, 0], target: [-0.6, 0, 0], inner_cone_deg: 20, outer_cone_deg: 30,
     color: '#ffffff', intensity: 12}
  - {type: point, position: [1.2, 0.3, 0], range: 1.0, color: '#80b0ff', intensity: 1.5}
objects:
  - {name: floor, primitive: plane, scale: 4, material: {color: '#cccccc', roughness: 0.9}}
