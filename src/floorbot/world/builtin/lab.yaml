format_version: 1
name: lab
description: 'Lab room of the image databases (Section 3.2.1): windows along the south wall (day set),
  two rows of ceiling lamps (night set); image grid 16 x 12 at 0.15 m from (1.5, 1.0).'
ceiling_height_m: 3.0
passage_contrast: low
lighting: exterior
ceiling: {material: ordinary, appearance: ceiling_tiles, color: 0.85}
floor: {material: ordinary, appearance: linoleum, color: 0.35}
home: {x: 0.6, y: 0.9, theta: 0.0}
walls:
- start: [6.12, -0.24]
  end: [6.12, 4.84]
  thickness_m: 0.24
  height_m: 3.0
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [-0.24, -0.12]
  end: [6.24, -0.12]
  thickness_m: 0.24
  height_m: 3.0
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [6.24, 4.72]
  end: [-0.24, 4.72]
  thickness_m: 0.24
  height_m: 3.0
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [-0.12, 4.84]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 3.0
  surface: {material: ordinary, appearance: paint, color: 0.8}
openings: []
windows:
- start: [0.5, -0.12]
  end: [1.9, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.4
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [2.3, -0.12]
  end: [3.7, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.4
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [4.1, -0.12]
  end: [5.5, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.4
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: table
  label: lab bench
  parts:
  - center: [0.225, 3.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.975, 3.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.975, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [0.225, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.1, 4.15]
    size: [1.8, 0.8]
    yaw_rad: 0.0
    z: [0.87, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [1.2925, 3.3075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.2925, 3.6925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.9075, 3.6925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.9075, 3.3075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1, 3.5]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1, 3.31]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: lab bench
  parts:
  - center: [2.225, 3.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.975, 3.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.975, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [2.225, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.87]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.1, 4.15]
    size: [1.8, 0.8]
    yaw_rad: 0.0
    z: [0.87, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.2925, 3.3075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2925, 3.6925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.9075, 3.6925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.9075, 3.3075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.1, 3.5]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.1, 3.31]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [5.78, 0.86]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.74]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.95, 1.3]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 1.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [5.78, 1.86]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.74]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.95, 2.3]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 2.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [5.78, 2.86]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.74]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.95, 3.3]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.78, 3.3]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [5.575, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.425, 4.525]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.425, 3.875]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.575, 3.875]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.0, 4.2]
    size: [1.2, 0.7]
    yaw_rad: 3.141593
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.61, 4.2]
    size: [0.42, 0.63]
    yaw_rad: 3.141593
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: cabinet
  parts:
  - center: [0.28, 2.2]
    size: [1.0, 0.45]
    yaw_rad: -1.570796
    z: [0.0, 1.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features: []
lights:
- kind: window
  position: [1.2, 0.4, 1.65]
  intensity: 5.25
  sets: [day]
- kind: window
  position: [3.0, 0.4, 1.65]
  intensity: 5.25
  sets: [day]
- kind: window
  position: [4.8, 0.4, 1.65]
  intensity: 5.25
  sets: [day]
- kind: lamp
  position: [1.5, 1.5, 2.95]
  intensity: 1.2
  sets: [night]
- kind: lamp
  position: [1.5, 3.1, 2.95]
  intensity: 1.2
  sets: [night]
- kind: lamp
  position: [3.0, 1.5, 2.95]
  intensity: 1.2
  sets: [night]
- kind: lamp
  position: [3.0, 3.1, 2.95]
  intensity: 1.2
  sets: [night]
- kind: lamp
  position: [4.5, 1.5, 2.95]
  intensity: 1.2
  sets: [night]
- kind: lamp
  position: [4.5, 3.1, 2.95]
  intensity: 1.2
  sets: [night]
rooms:
- name: lab
  label: lab
  polygon:
  - [6.0, 0.0]
  - [6.0, 4.6]
  - [0.0, 4.6]
  - [0.0, 0.0]
