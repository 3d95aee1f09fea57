format_version: 1
name: furnished
description: ''
ceiling_height_m: 2.5
passage_contrast: medium
lighting: mixed
ceiling: {material: ordinary, appearance: ceiling, color: 0.85}
floor: {material: ordinary, appearance: floor, color: 0.4}
home: {x: 1.0, y: 1.2, theta: 0.0}
walls:
- start: [0.0, 0.0]
  end: [8.0, 0.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [8.0, 0.0]
  end: [8.0, 6.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [8.0, 6.0]
  end: [0.0, 6.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [0.0, 6.0]
  end: [0.0, 0.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [6.0, 4.0]
  end: [7.9, 4.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: glass, appearance: glass, color: 0.7}
openings: []
windows: []
furniture:
- kind: table
  label: table
  parts:
  - center: [1.925, 2.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.075, 2.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.075, 3.375]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.925, 3.375]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.5, 3.0]
    size: [1.2, 0.8]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.692347, 2.107347]
    size: [0.035, 0.035]
    yaw_rad: 1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.692653, 2.492347]
    size: [0.035, 0.035]
    yaw_rad: 1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.307653, 2.492653]
    size: [0.035, 0.035]
    yaw_rad: 1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.307347, 2.107653]
    size: [0.035, 0.035]
    yaw_rad: 1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.5, 2.3]
    size: [0.42, 0.42]
    yaw_rad: 1.57
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.499849, 2.11]
    size: [0.04, 0.42]
    yaw_rad: 1.57
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.307347, 3.892347]
    size: [0.035, 0.035]
    yaw_rad: -1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.307653, 3.507347]
    size: [0.035, 0.035]
    yaw_rad: -1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.692653, 3.507653]
    size: [0.035, 0.035]
    yaw_rad: -1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.692347, 3.892653]
    size: [0.035, 0.035]
    yaw_rad: -1.57
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.5, 3.7]
    size: [0.42, 0.42]
    yaw_rad: -1.57
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.499849, 3.89]
    size: [0.04, 0.42]
    yaw_rad: -1.57
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: cabinet
  parts:
  - center: [7.4, 1.0]
    size: [0.8, 0.45]
    yaw_rad: 1.57
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: sofa
  label: sofa
  parts:
  - center: [4.525, 4.875]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [6.475, 4.875]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [6.475, 5.725]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [4.525, 5.725]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [5.5, 5.3]
    size: [2.0, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [5.5, 4.95]
    size: [2.0, 0.2]
    yaw_rad: 0.0
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [4.6, 5.3]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [6.4, 5.3]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: bed
  label: bed
  parts:
  - center: [5.771322, 1.57327]
    size: [0.06, 0.06]
    yaw_rad: 0.3
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.624675, 2.146579]
    size: [0.06, 0.06]
    yaw_rad: 0.3
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.228678, 3.42673]
    size: [0.06, 0.06]
    yaw_rad: 0.3
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.375325, 2.853421]
    size: [0.06, 0.06]
    yaw_rad: 0.3
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.5, 2.5]
    size: [2.0, 1.4]
    yaw_rad: 0.3
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [5.573324, 2.213345]
    size: [0.06, 1.4]
    yaw_rad: 0.3
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.39965, 5.44]
    size: [0.02, 0.35]
    yaw_rad: -1.57
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.40035, 4.56]
    size: [0.02, 0.35]
    yaw_rad: -1.57
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.23, 4.999865]
    size: [0.9, 0.01]
    yaw_rad: -1.57
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.57
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.57
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.57
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.57
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.57
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: table
  parts:
  - center: [4.625, 0.825]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [5.375, 0.825]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [5.375, 1.575]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.625, 1.575]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [5.0, 1.2]
    size: [0.8, 0.8]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: low step
  parts:
  - center: [4.0, 4.0]
    size: [0.3, 0.3]
    yaw_rad: 0.0
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: carpet
  polygon:
  - [1.0, 0.5]
  - [3.5, 0.5]
  - [3.5, 1.8]
  - [1.0, 1.8]
  height_m: 0.01
lights: []
rooms:
- name: r
  label: room
  polygon:
  - [0.0, 0.0]
  - [8.0, 0.0]
  - [8.0, 6.0]
  - [0.0, 6.0]
