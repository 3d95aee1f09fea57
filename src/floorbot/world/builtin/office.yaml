format_version: 1
name: office
description: 'Office room of the image databases (Section 3.2.1): windows along the north wall (day set),
  two ceiling lamps (night set); image grid 16 x 12 at 0.15 m from (0.8, 0.75).'
ceiling_height_m: 2.7
passage_contrast: low
lighting: exterior
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: carpet_tiles, color: 0.3}
home: {x: 3.6, y: 3.0, theta: -1.570796}
walls:
- start: [5.12, -0.24]
  end: [5.12, 4.24]
  thickness_m: 0.24
  height_m: 2.7
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [-0.24, -0.12]
  end: [5.24, -0.12]
  thickness_m: 0.24
  height_m: 2.7
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [5.24, 4.12]
  end: [-0.24, 4.12]
  thickness_m: 0.24
  height_m: 2.7
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [-0.12, 4.24]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.7
  surface: {material: ordinary, appearance: paint, color: 0.85}
openings: []
windows:
- start: [0.7, 4.12]
  end: [2.1, 4.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [2.8, 4.12]
  end: [4.2, 4.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: desk
  label: desk
  parts:
  - center: [2.075, 3.925]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.525, 3.925]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.525, 3.175]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.075, 3.175]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.3, 3.55]
    size: [1.6, 0.8]
    yaw_rad: 3.141593
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.725, 3.55]
    size: [0.45, 0.72]
    yaw_rad: 3.141593
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [1.4925, 2.6575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.4925, 3.0425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1075, 3.0425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1075, 2.6575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.3, 2.85]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.3, 2.66]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [4.925, 0.825]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.925, 2.375]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.175, 2.375]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.175, 0.825]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 1.6]
    size: [1.6, 0.8]
    yaw_rad: 1.570796
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 2.175]
    size: [0.45, 0.72]
    yaw_rad: 1.570796
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.8075, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.1925, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.1925, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.8075, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0, 1.6]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.81, 1.6]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 1.44]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.56]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 1.0]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 2.39]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.51]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 1.95]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: cabinet
  parts:
  - center: [2.9, 0.28]
    size: [0.8, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [4.94, 3.75]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.2]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.26, 3.75]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.2]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6, 3.92]
    size: [0.7, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.2]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6, 3.75]
    size: [0.7, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6, 3.75]
    size: [0.7, 0.35]
    yaw_rad: 3.141593
    z: [0.59, 0.61]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6, 3.75]
    size: [0.7, 0.35]
    yaw_rad: 3.141593
    z: [1.18, 1.2]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features: []
lights:
- kind: window
  position: [1.4, 3.6, 1.5]
  intensity: 4.2
  sets: [day]
- kind: window
  position: [3.5, 3.6, 1.5]
  intensity: 4.2
  sets: [day]
- kind: lamp
  position: [1.5, 2.0, 2.65]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [3.5, 2.0, 2.65]
  intensity: 1.5
  sets: [night]
rooms:
- name: office
  label: office
  polygon:
  - [5.0, 0.0]
  - [5.0, 4.0]
  - [0.0, 4.0]
  - [0.0, 0.0]
